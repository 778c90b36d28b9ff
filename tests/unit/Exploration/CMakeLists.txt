# Parallax::Exploration: readers, colour maps, probes, transfer functions, slices, geo.
parallax_add_gtest(ExplorationTests LABEL unit
  SOURCES TestExplorationReaders.cxx TestExplorationSection.cxx TestGeo.cxx
    TestProbeAndColor.cxx TestTimeAndMeasure.cxx TestExplorationFilters.cxx
  LIBRARIES Parallax::Exploration Parallax::Scene Parallax::IO Parallax::Core VTK::CommonDataModel
    VTK::RenderingCore VTK::RenderingVolume VTK::CommonColor VTK::CommonExecutionModel VTK::IOXML VTK::FiltersGeneral)

# Renders through the CLI's render extension (its source compiled in), against baselines.
parallax_add_gtest(ExplorationRenderTests LABEL render OFFSCREEN
  SOURCES TestExplorationRender.cxx
    "${CMAKE_SOURCE_DIR}/tools/cli/pxCliCommand.cxx"
    "${CMAKE_SOURCE_DIR}/tools/cli/commands/Exploration/pxExplorationStartup.cxx"
    "${CMAKE_SOURCE_DIR}/tests/render/pxImageComparison.cxx"
  LIBRARIES Parallax::Exploration Parallax::Scene Parallax::IO Parallax::Core
    nlohmann_json::nlohmann_json VTK::ImagingCore VTK::IOImage VTK::IOXML VTK::RenderingOpenGL2)
target_include_directories(ExplorationRenderTests PRIVATE
  "${CMAKE_SOURCE_DIR}/tools/cli" "${CMAKE_SOURCE_DIR}/tools/cli/commands/Exploration"
  "${CMAKE_SOURCE_DIR}/tests/render")

# End-to-end tests of `parallax` for the exploration formats and commands (label cli).
set(ex_out "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-exploration")
file(MAKE_DIRECTORY "${ex_out}")
set(ex_data "${PARALLAX_TEST_DATA_DIR}/Exploration")
set(ex_shared "${PARALLAX_SHARED_DATA_DIR}/datasets")
set(ex_run_and_check "${CMAKE_SOURCE_DIR}/tests/cli/RunAndCheck.cmake")

# exploration_cli_test(name RC n ARGS a;b;c [CHECKS extra -D options])
function(exploration_cli_test name rc)
  cmake_parse_arguments(arg "" "" "ARGS;CHECKS" ${ARGN})
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:parallax>;${arg_ARGS}")
  add_test(NAME cli.exploration.${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECT_RC=${rc} ${arg_CHECKS}
      -P "${ex_run_and_check}")
  set_tests_properties(cli.exploration.${name} PROPERTIES LABELS cli ENVIRONMENT "DISPLAY="
    TIMEOUT 120)
endfunction()

exploration_cli_test(info_las 0 ARGS info;${ex_data}/simple.las
  CHECKS "-DSTDOUT_REGEX=LAS point cloud.*Points: +1065.*\"Classification\".*range \\[1, 2\\]")
exploration_cli_test(info_mhd_json 0 ARGS info;--json;${ex_data}/HeadMRVolume.mhd
  CHECKS "-DSTDOUT_REGEX=\"points\": 124992")
exploration_cli_test(probe_point 0 ARGS probe;${ex_data}/HeadMRVolume.mhd;--point;40,80,120
  CHECKS "-DSTDOUT_REGEX=MetaImage: 32\n")
exploration_cli_test(probe_point_json 0
  ARGS probe;${ex_data}/HeadMRVolume.mhd;--point;42,80,120;--json
  CHECKS "-DSTDOUT_REGEX=\"valid\": true")
exploration_cli_test(probe_line_csv 0
  ARGS probe;${ex_data}/HeadMRVolume.mhd;--line;0,0,0:188,244,164;--samples;5;--csv;${ex_out}/line.csv
  CHECKS "-DEXPECT_FILE=${ex_out}/line.csv" "-DEXPECT_FILE_PREFIX=distance,x,y,z,valid,MetaImage\n0,0,0,0,1,")
exploration_cli_test(probe_outside 0 ARGS probe;${ex_data}/HeadMRVolume.mhd;--point;-50,0,0
  CHECKS "-DSTDOUT_REGEX=outside the data")
exploration_cli_test(error_probe_bad_point 2 ARGS probe;${ex_data}/HeadMRVolume.mhd;--point;1,2
  CHECKS "-DSTDERR_REGEX=--point: expected x,y,z" -DSTDERR_ONE_LINE=ON)
exploration_cli_test(error_probe_nothing 2 ARGS probe;${ex_data}/HeadMRVolume.mhd
  CHECKS "-DSTDERR_REGEX=give --point" -DSTDERR_ONE_LINE=ON)
exploration_cli_test(geo_csv 0
  ARGS geo;${ex_out}/in.csv;--origin;46.43,13.74,1615;--output;${ex_out}/enu.csv
  CHECKS "-DKEEP_FILE=${ex_out}/in.csv" "-DKEEP_CONTENT=lat,lon,h\n46.43,13.74,1615\n46.44,13.74,1615\n"
    "-DEXPECT_FILE=${ex_out}/enu.csv" "-DEXPECT_FILE_PREFIX=x,y,z\n0.0000,0.0000,0.0000\n0.0000,1111.")
exploration_cli_test(geo_vtp_json 0
  ARGS geo;${ex_out}/in2.csv;--output;${ex_out}/enu.vtp;--json
  CHECKS "-DKEEP_FILE=${ex_out}/in2.csv" "-DKEEP_CONTENT=lat,lon,h\n46.43,13.74,1615\n"
    "-DEXPECT_FILE=${ex_out}/enu.vtp" "-DEXPECT_FILE_PREFIX=<VTKFile" "-DSTDOUT_REGEX=\"points\": 1")
exploration_cli_test(error_geo_header 2 ARGS geo;${ex_out}/bad.csv;--output;${ex_out}/bad-out.csv
  CHECKS "-DKEEP_FILE=${ex_out}/bad.csv" "-DKEEP_CONTENT=latitude,longitude\n1,2\n"
    "-DSTDERR_REGEX=bad.csv: a geo CSV needs the header 'lat,lon,h'" -DSTDERR_ONE_LINE=ON)
exploration_cli_test(error_geo_output 2 ARGS geo;${ex_out}/in.csv;--output;${ex_out}/x.obj
  CHECKS "-DSTDERR_REGEX=must be .vtp or .csv" -DSTDERR_ONE_LINE=ON)
exploration_cli_test(render_color_by 0
  ARGS render;${ex_data}/simple.las;--color-by;Classification;--colormap;categorical;-o;${ex_out}/las.png;-s;200x150
  CHECKS "-DEXPECT_FILE=${ex_out}/las.png")
exploration_cli_test(render_volume 0
  ARGS render;${ex_data}/HeadMRVolume.mhd;--volume;-o;${ex_out}/volume.png;-s;200x150
  CHECKS "-DEXPECT_FILE=${ex_out}/volume.png")
exploration_cli_test(render_slice 0
  ARGS render;${ex_data}/HeadMRVolume.mhd;--slice;z:80;--slice;x:90;-o;${ex_out}/slice.png;-s;200x150
  CHECKS "-DEXPECT_FILE=${ex_out}/slice.png")
exploration_cli_test(error_render_colormap 2
  ARGS render;${ex_data}/simple.las;--color-by;Intensity;--colormap;jet;-o;${ex_out}/x.png
  CHECKS "-DSTDERR_REGEX=unknown colour map 'jet'" -DSTDERR_ONE_LINE=ON)
exploration_cli_test(error_render_array 2
  ARGS render;${ex_data}/simple.las;--color-by;Pressure;-o;${ex_out}/x.png
  CHECKS "-DSTDERR_REGEX=--color-by: no object could be coloured.*Intensity" -DSTDERR_ONE_LINE=ON)
exploration_cli_test(error_render_slice_outside 2
  ARGS render;${ex_data}/HeadMRVolume.mhd;--slice;z:999;-o;${ex_out}/x.png
  CHECKS "-DSTDERR_REGEX=--slice: the plane z = 999 misses the data" -DSTDERR_ONE_LINE=ON)
exploration_cli_test(error_render_software 2
  ARGS render;${ex_data}/simple.las;--color-by;Intensity;--renderer;software;-o;${ex_out}/x.png
  CHECKS "-DSTDERR_REGEX=work with the OpenGL renderer" -DSTDERR_ONE_LINE=ON)
# Shared files (registered only where the collection is present).
if(EXISTS "${ex_shared}/volumes/DICOM_Stack/1-1.dcm")
  exploration_cli_test(info_dicom 0 ARGS info;${ex_shared}/volumes/DICOM_Stack/1-2.dcm
    CHECKS "-DSTDOUT_REGEX=DICOM series.*Dimensions: 512 x 512 x 3.*range \\[0, 346\\]")
  exploration_cli_test(info_dicom_folder 0 ARGS info;${ex_shared}/volumes/DICOM_Stack
    CHECKS "-DSTDOUT_REGEX=DICOM series.*Dimensions: 512 x 512 x 3")
endif()
if(EXISTS "${ex_shared}/volumes/headsq/quarter.nhdr")
  exploration_cli_test(info_nrrd 0 ARGS info;${ex_shared}/volumes/headsq/quarter.nhdr
    CHECKS "-DSTDOUT_REGEX=NRRD.*Dimensions: 64 x 64 x 93.*range \\[0, 3926\\]")
endif()
if(EXISTS "${ex_shared}/geo/korita-zbevnica.gpx")
  exploration_cli_test(geo_gpx_json 0
    ARGS geo;${ex_shared}/geo/korita-zbevnica.gpx;--origin;45.4,14.1,800;--json
    CHECKS "-DSTDOUT_REGEX=\"driver\": \"GPX\".*\"points\": 873")
endif()
exploration_cli_test(geo_utm_csv 0
  ARGS geo;${ex_out}/utm.csv;--utm;31N;--origin;0,3,0;--output;${ex_out}/utm-enu.csv
  CHECKS "-DKEEP_FILE=${ex_out}/utm.csv" "-DKEEP_CONTENT=easting,northing,h\n500000,0,0\n"
    "-DEXPECT_FILE=${ex_out}/utm-enu.csv" "-DEXPECT_FILE_PREFIX=x,y,z\n0.0000,0.0000,0.0000\n")
exploration_cli_test(error_geo_utm_zone 2 ARGS geo;${ex_out}/utm.csv;--utm;33X;--json
  CHECKS "-DSTDERR_REGEX=--utm: expected ZONE and N or S" -DSTDERR_ONE_LINE=ON)
exploration_cli_test(stats_json 0 ARGS stats;${ex_data}/simple.las;--array;Classification;--bins;2;--json
  CHECKS "-DSTDOUT_REGEX=\"count\": 1065.*\"histogram\": \\[[^]]*[0-9]+,[^]]*[0-9]+[^]]*\\].*\"max\": 2\\.0.*\"min\": 1\\.0")
exploration_cli_test(error_stats_array 2 ARGS stats;${ex_data}/simple.las;--array;Nope
  CHECKS "-DSTDERR_REGEX=no array 'Nope'" -DSTDERR_ONE_LINE=ON)
# A scene file whose node carries an "exploration" section (what the app saves): `render`
# draws its volume, slices and window/level; a malformed section is the object's error.
file(WRITE "${ex_out}/section.parallax.json" "{\"format\": \"parallax-scene\", \"version\": 1,
  \"nodes\": [{\"name\": \"head\", \"object\": {\"file\": \"${ex_data}/HeadMRVolume.mhd\"},
    \"exploration\": {\"volume\": true, \"volume_preset\": \"mr\",
      \"slices\": [{\"axis\": \"z\", \"position\": 41}, {\"origin\": [94, 122, 82],
        \"normal\": [1, 0, 1]}], \"window\": 60, \"level\": 50}}]}\n")
file(WRITE "${ex_out}/bad-section.parallax.json" "{\"format\": \"parallax-scene\", \"version\": 1,
  \"nodes\": [{\"name\": \"head\", \"object\": {\"file\": \"${ex_data}/HeadMRVolume.mhd\"},
    \"exploration\": {\"slices\": [{\"axis\": \"w\", \"position\": 41}]}}]}\n")
exploration_cli_test(render_scene_section 0
  ARGS render;${ex_out}/section.parallax.json;-o;${ex_out}/section.png;-s;200x150
  CHECKS "-DEXPECT_FILE=${ex_out}/section.png")
# A custom colour map (transfer_function on a surface coloured by an array) from a scene file.
exploration_cli_test(render_custom_colormap 0
  ARGS render;${ex_data}/custom_colormap.parallax.json;-o;${ex_out}/custom-colormap.png;-s;200x150
  CHECKS "-DEXPECT_FILE=${ex_out}/custom-colormap.png")
exploration_cli_test(render_slice_oblique 0
  ARGS render;${ex_data}/HeadMRVolume.mhd;--slice;oblique:94,122,82:1,0,1;-o;${ex_out}/oblique.png;-s;200x150
  CHECKS "-DEXPECT_FILE=${ex_out}/oblique.png")
exploration_cli_test(error_render_bad_section 2
  ARGS render;${ex_out}/bad-section.parallax.json;-o;${ex_out}/x.png
  CHECKS "-DSTDERR_REGEX='head': .*exploration.*slices/0/axis.*must be" -DSTDERR_ONE_LINE=ON)
# Time-varying data (.pvd): the colour range over all time steps, in stats and render.
set(ex_series "${ex_data}/timeseries")
exploration_cli_test(info_pvd 0 ARGS info;${ex_series}/wave.pvd
  CHECKS "-DSTDOUT_REGEX=ParaView data collection.*Points: +20")
exploration_cli_test(stats_over_time 0 ARGS stats;${ex_series}/wave.pvd;--array;height;--over-time
  CHECKS "-DSTDOUT_REGEX=Over time \\(3 time steps\\): range -2.44383 \\.\\. 2.49374\n  t = 0: -0.756802 \\.\\. 0.909297\n  t = 0.5: -1.4663 \\.\\. 1.49624\n  t = 1.5: -2.44383 \\.\\. 2.49374")
exploration_cli_test(stats_over_time_json 0
  ARGS stats;${ex_series}/wave.pvd;--array;cell:pressure;--over-time;--json
  CHECKS "-DSTDOUT_REGEX=\"over_time\": {[^}]*\"range\": \\[[^]]*0\\.0,[^]]*26\\.0[^]]*\\]")
exploration_cli_test(render_range_over_time 0
  ARGS render;${ex_series}/wave.pvd;--color-by;height;--range-over-time;-o;${ex_out}/wave-time.png;-s;200x150
  CHECKS "-DEXPECT_FILE=${ex_out}/wave-time.png")
exploration_cli_test(error_range_over_time_alone 2
  ARGS render;${ex_series}/wave.pvd;--range-over-time;-o;${ex_out}/x.png
  CHECKS "-DSTDERR_REGEX=--range-over-time requires --color-by" -DSTDERR_ONE_LINE=ON)
# Distance and angle: coordinates and point ids (the plane's corners 0 and 19 are 5 apart).
exploration_cli_test(measure_coordinates 0
  ARGS measure;--distance;0,0,0;3,4,12;--angle;1,0,0;0,0,0;1,1,0
  CHECKS "-DSTDOUT_REGEX=Distance: 13 from \\(0, 0, 0\\) to \\(3, 4, 12\\)\nAngle: 45 degrees at \\(0, 0, 0\\)")
exploration_cli_test(measure_ids_json 0
  ARGS measure;${ex_series}/wave_000.vtp;--distance;id:0;id:19;--angle;id:4;id:0;id:19;--json
  CHECKS "-DSTDOUT_REGEX=\"degrees\": 36\\.8698976458440[0-9]*.*\"value\": 5\\.0")
exploration_cli_test(error_measure_id 2
  ARGS measure;${ex_series}/wave_000.vtp;--distance;id:0;id:20
  CHECKS "-DSTDERR_REGEX=--distance: point id 20 does not exist \\(the data has 20 points\\)" -DSTDERR_ONE_LINE=ON)
exploration_cli_test(error_measure_nothing 2 ARGS measure;${ex_series}/wave_000.vtp
  CHECKS "-DSTDERR_REGEX=give --distance" -DSTDERR_ONE_LINE=ON)
# The clip_box filter from the command line (8 points of the plane lie in the box).
exploration_cli_test(apply_clip_box 0
  ARGS apply;${ex_series}/wave_000.vtp;-f;clip_box;--set;min=0.5,0.5,-1;--set;max=2.5,2,1;-o;${ex_out}/clip-box.vtu;--json
  CHECKS "-DSTDOUT_REGEX=\"tuples\": 8" "-DEXPECT_FILE=${ex_out}/clip-box.vtu" "-DEXPECT_FILE_PREFIX=<")
