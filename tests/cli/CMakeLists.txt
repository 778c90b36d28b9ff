# End-to-end tests of build/bin/parallax: render, info, and the error paths (exit code 2,
# one line on stderr).
set(out "${CMAKE_BINARY_DIR}/Testing/Temporary/cli")
file(MAKE_DIRECTORY "${out}")
set(demo "${CMAKE_SOURCE_DIR}/data/demo/demo.parallax.json")
set(data "${PARALLAX_TEST_DATA_DIR}")

# parallax_cli_test(name RC n ARGS a;b;c [extra -D options])
function(parallax_cli_test name rc)
  cmake_parse_arguments(arg "" "" "ARGS;CHECKS" ${ARGN})
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:parallax>;${arg_ARGS}")
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECT_RC=${rc} ${arg_CHECKS}
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunAndCheck.cmake")
  # No display: render must work without one, and must never need one.
  set_tests_properties(cli.${name} PROPERTIES LABELS cli ENVIRONMENT "DISPLAY=" TIMEOUT 120)
endfunction()

parallax_cli_test(help 0 ARGS --help CHECKS "-DSTDOUT_REGEX=render.*info")
parallax_cli_test(version 0 ARGS --version CHECKS "-DSTDOUT_REGEX=^parallax [0-9]+\\.[0-9]+")
parallax_cli_test(formats 0 ARGS formats CHECKS "-DSTDOUT_REGEX=\\*\\.pcd.*sphere")
parallax_cli_test(render_demo 0 ARGS render;${demo};--output;${out}/demo.png;--size;320x180
  CHECKS "-DEXPECT_FILE=${out}/demo.png")
parallax_cli_test(render_data_file 0
  ARGS render;${data}/cube1.off;-o;${out}/cube.png;--camera;iso;--zoom;1.2
  CHECKS "-DEXPECT_FILE=${out}/cube.png")
parallax_cli_test(render_explicit_camera 0
  ARGS render;${data}/color.ply;-o;${out}/color.png;-s;200x150;--camera-position;0,0,3;--camera-focal-point;0,0,0;--camera-view-up;0,1,0;--camera-view-angle;40
  CHECKS "-DEXPECT_FILE=${out}/color.png")
parallax_cli_test(info_text 0 ARGS info;${data}/cylinder.om
  CHECKS "-DSTDOUT_REGEX=Points: +66.*polys 128")
parallax_cli_test(info_json 0 ARGS info;--json;${data}/cloud_bin_0.pcd
  CHECKS "-DSTDOUT_REGEX=\"points\": 3903")
parallax_cli_test(info_scene 0 ARGS info;${demo} CHECKS "-DSTDOUT_REGEX=Parallax scene.*Spot")
parallax_cli_test(info_scene_json 0 ARGS info;--json;${demo}
  CHECKS "-DSTDOUT_REGEX=\"node_count\": [0-9]+.*\"children\"")
parallax_cli_test(info_several_json 0 ARGS info;--json;${data}/cylinder.om;${data}/cube-minimal.om
  CHECKS "-DSTDOUT_REGEX=^\\[.*\"points\": 66.*\"points\": 8")

# Error paths: exit 2 and one clear line naming the file.
parallax_cli_test(error_no_such_file 2 ARGS info;/no/such/file.ply
  CHECKS "-DSTDERR_REGEX=/no/such/file.ply: no such file" -DSTDERR_ONE_LINE=ON)
parallax_cli_test(error_unknown_command 2 ARGS frobnicate
  CHECKS "-DSTDERR_REGEX=error" -DSTDERR_ONE_LINE=ON)
parallax_cli_test(error_bad_size 2 ARGS render;${demo};-o;${out}/x.png;--size;big
  CHECKS "-DSTDERR_REGEX=--size: expected WxH" -DSTDERR_ONE_LINE=ON)
parallax_cli_test(error_bad_camera 2 ARGS render;${demo};-o;${out}/x.png;--camera;sideways
  CHECKS "-DSTDERR_REGEX=unknown view 'sideways'" -DSTDERR_ONE_LINE=ON)
parallax_cli_test(error_missing_output 2 ARGS render;${demo}
  CHECKS "-DSTDERR_REGEX=--output" -DSTDERR_ONE_LINE=ON)
parallax_cli_test(error_output_folder 2 ARGS render;${demo};-o;/no/such/folder/x.png
  CHECKS "-DSTDERR_REGEX=output folder does not exist" -DSTDERR_ONE_LINE=ON)
parallax_cli_test(error_unsupported_type 2 ARGS info;${CMAKE_CURRENT_SOURCE_DIR}/RunAndCheck.cmake
  CHECKS "-DSTDERR_REGEX=unsupported file type '.cmake'" -DSTDERR_ONE_LINE=ON)
parallax_cli_test(error_corrupt_file 2 ARGS info;${out}/corrupt.ply
  CHECKS "-DKEEP_FILE=${out}/corrupt.ply" "-DKEEP_CONTENT=ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\nend_header\nxx"
    "-DSTDERR_REGEX=corrupt.ply: .*truncated" -DSTDERR_ONE_LINE=ON)
parallax_cli_test(error_bad_scene 2 ARGS render;${out}/bad.parallax.json;-o;${out}/bad.png
  CHECKS "-DKEEP_FILE=${out}/bad.parallax.json"
    "-DKEEP_CONTENT={\"format\": \"parallax-scene\", \"version\": 1, \"nodes\": [{\"name\": 3}]}"
    "-DSTDERR_REGEX=bad.parallax.json: at /nodes/0/name: must be a string" -DSTDERR_ONE_LINE=ON)
# A failed render never replaces an existing image.
parallax_cli_test(error_keeps_old_output 2 ARGS render;/no/such/scene.parallax.json;-o;${out}/keep.png
  CHECKS "-DKEEP_FILE=${out}/keep.png" "-DKEEP_CONTENT=old image" -DSTDERR_ONE_LINE=ON)

# The installed tree works on its own: the binary finds its libraries (RPATH) and the demo
# scene under share/parallax, without the source tree.
add_test(NAME cli.installed_tree_renders
  COMMAND sh -c "rm -rf '${out}/prefix' && '${CMAKE_COMMAND}' --install '${CMAKE_BINARY_DIR}' --prefix '${out}/prefix' >/dev/null && cd / && '${out}/prefix/bin/parallax' render '${out}/prefix/share/parallax/demo/demo.parallax.json' -o '${out}/installed.png' -s 64x64 && test -s '${out}/installed.png'")
set_tests_properties(cli.installed_tree_renders PROPERTIES LABELS cli ENVIRONMENT "DISPLAY=")

# Viewer-centred projection (`parallax projection`): values against closed forms in Python.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME cli.projection_values
    COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/check_projection.py"
      "$<TARGET_FILE:parallax>" "${CMAKE_SOURCE_DIR}/data/displays")
  set_tests_properties(cli.projection_values PROPERTIES LABELS cli)
  # Random bytes and truncated copies of every test file through every reader.
  add_test(NAME cli.damaged_inputs
    COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/check_damaged_inputs.py"
      "$<TARGET_FILE:parallax>" "${PARALLAX_TEST_DATA_DIR}" "${out}/damaged")
  set_tests_properties(cli.damaged_inputs PROPERTIES LABELS cli TIMEOUT 900)
endif()
parallax_cli_test(projection_text 0 ARGS projection;--display;cave5;--head;0,1.7,0,30,0,0
  CHECKS "-DSTDOUT_REGEX=Screen front.*Screen left.*Screen right.*Screen back.*Screen floor")
parallax_cli_test(error_projection_behind 2 ARGS projection;-d;monitor;--head;0,0,-1
  CHECKS "-DSTDERR_REGEX=skipped: the eye .* is behind the screen plane.*nothing to project")
parallax_cli_test(projection_skips_one_screen 0 ARGS projection;-d;workbench;--head;0,0.5,1.4
  CHECKS "-DSTDERR_REGEX=screen 'table' skipped" "-DSTDOUT_REGEX=Screen wall")
parallax_cli_test(error_bad_display 2 ARGS projection;-d;${out}/bad-display.json;--head;0,0,1
  CHECKS "-DKEEP_FILE=${out}/bad-display.json"
    "-DKEEP_CONTENT={\"name\": \"x\", \"screens\": [{\"name\": \"s\", \"lower_left\": [0,0,0], \"lower_right\": [1,0,0], \"upper_left\": [0.5,1,0]}]}"
    "-DSTDERR_REGEX=bad-display.json: at /screens/0: the corners are not rectangular" -DSTDERR_ONE_LINE=ON)
parallax_cli_test(error_bad_head 2 ARGS projection;-d;monitor;--head;1,2
  CHECKS "-DSTDERR_REGEX=--head: expected 3 or 6 numbers" -DSTDERR_ONE_LINE=ON)

# Viewer-centred rendering and the perception study.
parallax_cli_test(render_display_per_screen 0
  ARGS render;${demo};--display;cave4;--head;0,1.7,0.3;--stereo;anaglyph;-s;64x64;-o;${out}/cave.png
  CHECKS "-DEXPECT_FILE=${out}/cave-front.png")
parallax_cli_test(render_display_tiled 0
  ARGS render;${demo};--display;workbench;--head;0,1.6,1.5,0,-30,0;--tile;-s;64x48;-o;${out}/bench.png
  CHECKS "-DEXPECT_FILE=${out}/bench.png")
parallax_cli_test(error_render_bad_stereo 2
  ARGS render;${demo};--display;monitor;--stereo;wobble;-o;${out}/x.png
  CHECKS "-DSTDERR_REGEX=--stereo: unknown mode 'wobble'" -DSTDERR_ONE_LINE=ON)
parallax_cli_test(error_render_head_without_display 2
  ARGS render;${demo};--head;0,0,1;-o;${out}/x.png
  CHECKS "-DSTDERR_REGEX=need --display" -DSTDERR_ONE_LINE=ON)
parallax_cli_test(perception_table 0
  ARGS perception;-d;monitor;--true-head;0.1,0,0.6;--assumed-head;0,0,0.6;--samples;3
  CHECKS "-DSTDOUT_REGEX=-1 +-0.16666")
parallax_cli_test(perception_plot 0
  ARGS perception;-d;monitor;--true-head;0.1,0,0.6;--assumed-head;0,0,0.6;--plot;${out}/perception.png;--csv;${out}/perception.csv
  CHECKS "-DEXPECT_FILE=${out}/perception.png")
parallax_cli_test(error_perception_behind 2
  ARGS perception;-d;monitor;--true-head;0,0,-1;--assumed-head;0,0,0.6
  CHECKS "-DSTDERR_REGEX=both heads must be in front" -DSTDERR_ONE_LINE=ON)
parallax_cli_test(render_scene_with_stored_display 0
  ARGS render;${CMAKE_SOURCE_DIR}/data/demo/workbench.parallax.json;-s;48x32;-o;${out}/wb.png
  CHECKS "-DEXPECT_FILE=${out}/wb-table.png")
parallax_cli_test(render_scene_display_none 0
  ARGS render;${CMAKE_SOURCE_DIR}/data/demo/workbench.parallax.json;--display;none;-s;48x32;-o;${out}/wbnone.png
  CHECKS "-DEXPECT_FILE=${out}/wbnone.png")

# The software reference pipeline through the CLI.
parallax_cli_test(render_software 0
  ARGS render;${demo};--renderer;software;--shading;gouraud;--culling;off;--depth-bits;16;--threads;2;-s;160x90;-o;${out}/software.png
  CHECKS "-DEXPECT_FILE=${out}/software.png")
parallax_cli_test(render_gpu_gouraud 0
  ARGS render;${demo};--shading;gouraud;-s;160x90;-o;${out}/gpu-gouraud.png
  CHECKS "-DEXPECT_FILE=${out}/gpu-gouraud.png")
parallax_cli_test(render_gpu_hybrid 0
  ARGS render;${demo};--shading;hybrid;-s;160x90;-o;${out}/gpu-hybrid.png
  CHECKS "-DEXPECT_FILE=${out}/gpu-hybrid.png")
# The shading section from the command line: coefficients, highlight term, lights and user
# clipping planes, on both renderers; bad values name the option.
parallax_cli_test(render_gpu_blinn_clip 0
  ARGS render;${demo};--specular;blinn;--ks;0.8;--exponent;40;--clip-plane;1,0,0,0;--light;directional:0,1,1;-s;160x90;-o;${out}/gpu-blinn-clip.png
  CHECKS "-DEXPECT_FILE=${out}/gpu-blinn-clip.png")
parallax_cli_test(render_software_blinn_clip 0
  ARGS render;${demo};--renderer;software;--specular;blinn;--ka;0.2;--clip-plane;0,1,0,-0.1;-s;160x90;-o;${out}/sw-blinn-clip.png
  CHECKS "-DEXPECT_FILE=${out}/sw-blinn-clip.png")
parallax_cli_test(error_bad_clip_plane 2
  ARGS render;${demo};--clip-plane;1,2;-o;${out}/bad-clip.png
  CHECKS "-DSTDERR_REGEX=--clip-plane" -DNO_OUTPUT_FILE=${out}/bad-clip.png)
parallax_cli_test(error_bad_light 2
  ARGS render;${demo};--light;spot:1,2,3;-o;${out}/x.png
  CHECKS "-DSTDERR_REGEX=--light")
parallax_cli_test(error_ka_out_of_range 2
  ARGS render;${demo};--ka;1.5;-o;${out}/x.png
  CHECKS "-DSTDERR_REGEX=--ka")
parallax_cli_test(error_depth_bits_needs_software 2
  ARGS render;${demo};--depth-bits;16;-o;${out}/x.png
  CHECKS "-DSTDERR_REGEX=options of the software" -DSTDERR_ONE_LINE=ON)
parallax_cli_test(render_opengl_flat_culled 0
  ARGS render;${demo};--shading;flat;--culling;on;-s;160x90;-o;${out}/flat.png
  CHECKS "-DEXPECT_FILE=${out}/flat.png")
parallax_cli_test(compare_shadings 0
  ARGS compare;${demo};-s;96x54;-o;${out}/compare.png
  CHECKS "-DEXPECT_FILE=${out}/compare.png" "-DSTDOUT_REGEX=gouraud.*phong +[0-9.]+ +0 +0 +0")

# Filters: the registry's listing and `apply` (results checked against the unit tests' numbers).
parallax_cli_test(filters_json 0 ARGS filters;--json
  CHECKS "-DSTDOUT_REGEX=\"name\": \"clip\".*\"name\": \"decimate\".*\"maximum\": 0\\.999")
parallax_cli_test(apply_clip 0
  ARGS apply;${data}/cube1.off;--filter;clip;--set;normal=0,0,1;-o;${out}/clip.vtp;--json
  CHECKS "-DEXPECT_FILE=${out}/clip.vtp" "-DEXPECT_FILE_PREFIX=<?xml version" "-DSTDOUT_REGEX=\"format\": \"clip output\",.*\"points\": [1-9][0-9]+")
parallax_cli_test(apply_decimate 0
  ARGS apply;${data}/cube1.off;--filter;decimate;--set;reduction=0.5;-o;${out}/decimated.stl
  CHECKS "-DEXPECT_FILE=${out}/decimated.stl" -DEXPECT_FILE_MIN_SIZE=10000)
parallax_cli_test(apply_bad_property 2
  ARGS apply;${data}/cube1.off;--filter;clip;--set;normal=0,0;-o;${out}/never.vtp
  CHECKS "-DSTDERR_REGEX=takes 3 numbers, got 2" -DSTDERR_ONE_LINE=ON)
parallax_cli_test(apply_unknown_filter 2
  ARGS apply;${data}/cube1.off;--filter;warp;-o;${out}/never.vtp
  CHECKS "-DSTDERR_REGEX=unknown filter 'warp' \\(expected one of: clip" -DSTDERR_ONE_LINE=ON)
parallax_cli_test(apply_image_as_vti 2
  ARGS apply;${data}/cube1.off;--filter;shrink;-o;${out}/never.vti
  CHECKS "-DSTDERR_REGEX=only image data can be written as \\.vti" -DSTDERR_ONE_LINE=ON)
parallax_cli_test(depth_precision_json 0
  ARGS depth-precision;--format;16;--near;0.1;--json
  CHECKS "-DSTDOUT_REGEX=\"format\": \"16\".*\"ratio\": (0\\.[7-9]|1\\.[0-4])")
parallax_cli_test(depth_precision_bad_format 2 ARGS depth-precision;--format;8
  CHECKS "-DSTDERR_REGEX=expected 16, 24, 32 or 32f" -DSTDERR_ONE_LINE=ON)
