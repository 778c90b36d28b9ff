# Unit tests of Parallax::Mocap: the readers against the shared files' PROVENANCE values, the
# writers' round trips, forward kinematics, the VTK readers; and `parallax info/export` end to end.
parallax_add_gtest(MocapTests LABEL unit
  SOURCES
    TestBvhFile.cxx
    TestC3DReader.cxx
    TestC3DWriter.cxx
    TestMarkerText.cxx
    TestMocapVtkReaders.cxx
  LIBRARIES Parallax::Mocap Parallax::IO VTK::CommonCore VTK::CommonDataModel
    VTK::CommonExecutionModel)

# CLI end to end (same runner as tests/cli): cli.mocap.<name>.
set(mocap_out "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-mocap")
file(MAKE_DIRECTORY "${mocap_out}")
set(mocap_data "${PARALLAX_TEST_DATA_DIR}/Mocap")
set(mocap_shared "${PARALLAX_SHARED_DATA_DIR}/mocap")

# mocap_cli_test(name RC n ARGS a;b;c [CHECKS -D...] [NEEDS file])
function(mocap_cli_test name rc)
  cmake_parse_arguments(arg "" "NEEDS" "ARGS;CHECKS" ${ARGN})
  if(arg_NEEDS AND NOT EXISTS "${arg_NEEDS}")
    return() # shared file absent
  endif()
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:parallax>;${arg_ARGS}")
  add_test(NAME cli.mocap.${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECT_RC=${rc} ${arg_CHECKS}
      -P "${CMAKE_SOURCE_DIR}/tests/cli/RunAndCheck.cmake")
  set_tests_properties(cli.mocap.${name} PROPERTIES LABELS cli ENVIRONMENT "DISPLAY=" TIMEOUT 120)
endfunction()

mocap_cli_test(info_c3d_json 0 ARGS info;--json;${mocap_data}/Eb015si.c3d
  CHECKS "-DSTDOUT_REGEX=\"analog_channels\": 16.*\"analog_rate\": 200.0.*\"events\": \\[.*\"RIC\".*\"first_frame\": 1.*\"format\": \"c3d\".*\"frames\": 450.*\"groups\": {.*\"FPLOC\".*\"labels\": \\[.*\"RFT1\".*\"last_frame\": 450.*\"point_rate\": 50.0.*\"points\": 26.*\"processor\": \"mips\".*\"storage\": \"int16\".*\"warnings\": \\[")
mocap_cli_test(info_c3d_dec 0 ARGS info;--json;${mocap_data}/Eb015vi.c3d
  CHECKS "-DSTDOUT_REGEX=\"processor\": \"dec\"")
mocap_cli_test(info_c3d_text 0 ARGS info;${mocap_data}/MyCube.c3d
  CHECKS "-DSTDOUT_REGEX=Format: C3D \\(intel, float\\).*Points: 14.*Frames: 1 ")
mocap_cli_test(info_c3d_quirks 0 ARGS info;--json;${mocap_shared}/BTKData/MACsample.c3d
  NEEDS "${mocap_shared}/BTKData/MACsample.c3d"
  CHECKS "-DSTDOUT_REGEX=\"warnings\": \\[[^]]*scale-mismatch")
mocap_cli_test(info_trc_json 0 ARGS info;--json;${mocap_shared}/opensim-models/subject01_walk1.trc
  NEEDS "${mocap_shared}/opensim-models/subject01_walk1.trc"
  CHECKS "-DSTDOUT_REGEX=\"format\": \"trc\".*\"frames\": 151.*\"points\": 41")
mocap_cli_test(info_bvh_json 0 ARGS info;--json;${mocap_shared}/bvh-python/test_freebvh.bvh
  NEEDS "${mocap_shared}/bvh-python/test_freebvh.bvh"
  CHECKS "-DSTDOUT_REGEX=\"channels\": 168.*\"format\": \"bvh\".*\"frames\": 69.*\"joints\": 55")
mocap_cli_test(export_csv 0
  ARGS export;${mocap_data}/Eb015vi.c3d;--format;csv;--output;${mocap_out}/eb015.csv)
mocap_cli_test(export_csv_to_trc 0
  ARGS export;${mocap_out}/eb015.csv;--format;trc;--output;${mocap_out}/eb015-from-csv.trc)
set_tests_properties(cli.mocap.export_csv_to_trc PROPERTIES DEPENDS cli.mocap.export_csv)
mocap_cli_test(export_csv_check 0 ARGS info;--json;${mocap_out}/eb015-from-csv.trc
  CHECKS "-DSTDOUT_REGEX=\"frames\": 450.*\"invalid_samples\": 226.*\"labels\": \\[[^]]*\"RFT1\"")
set_tests_properties(cli.mocap.export_csv_check PROPERTIES DEPENDS cli.mocap.export_csv_to_trc)
mocap_cli_test(export_c3d 0
  ARGS export;${mocap_data}/Eb015si.c3d;-o;${mocap_out}/eb015.c3d)
mocap_cli_test(export_c3d_check 0 ARGS info;--json;${mocap_out}/eb015.c3d
  CHECKS "-DSTDOUT_REGEX=\"frames\": 450.*\"processor\": \"intel\".*\"storage\": \"float\"")
set_tests_properties(cli.mocap.export_c3d_check PROPERTIES DEPENDS cli.mocap.export_c3d)
mocap_cli_test(export_trc 0
  ARGS export;${mocap_data}/MyCube.c3d;--format;trc;--output;${mocap_out}/cube.trc)
mocap_cli_test(export_trc_check 0 ARGS info;--json;${mocap_out}/cube.trc
  CHECKS "-DSTDOUT_REGEX=\"format\": \"trc\".*\"points\": 14")
set_tests_properties(cli.mocap.export_trc_check PROPERTIES DEPENDS cli.mocap.export_trc)
mocap_cli_test(render_c3d 0
  ARGS render;${mocap_data}/Eb015pi.c3d;--output;${mocap_out}/eb015.png;--size;160x120
  CHECKS "-DEXPECT_FILE=${mocap_out}/eb015.png")

# Bad files: exit 2, one line naming the file and the reason.
mocap_cli_test(error_empty 2 ARGS info;--json;${mocap_data}/Empty.c3d
  CHECKS "-DSTDERR_REGEX=Empty.c3d: .*empty" -DSTDERR_ONE_LINE=ON)
mocap_cli_test(error_bad_offset 2 ARGS info;${mocap_data}/badParameterOffset.c3d
  CHECKS "-DSTDERR_REGEX=badParameterOffset.c3d: bad parameter offset" -DSTDERR_ONE_LINE=ON)
mocap_cli_test(error_truncated_trc 2 ARGS info;${mocap_data}/Truncated.trc
  CHECKS "-DSTDERR_REGEX=Truncated.trc: truncated TRC header" -DSTDERR_ONE_LINE=ON)
mocap_cli_test(error_export_truncated_trc 2
  ARGS export;${mocap_data}/Truncated.trc;-o;${mocap_out}/never.csv
  CHECKS "-DSTDERR_REGEX=Truncated.trc: truncated" -DSTDERR_ONE_LINE=ON)
mocap_cli_test(error_render_bad_c3d 2
  ARGS render;${mocap_data}/badParameterOffset.c3d;-o;${mocap_out}/never.png
  CHECKS "-DSTDERR_REGEX=badParameterOffset.c3d: .*bad parameter offset")
mocap_cli_test(error_export_format 2
  ARGS export;${mocap_data}/MyCube.c3d;-o;${mocap_out}/cube.xyz
  CHECKS "-DSTDERR_REGEX=cube.xyz: cannot tell the export format" -DSTDERR_ONE_LINE=ON)

# Processor types, storages and rotations on the command line.
mocap_cli_test(export_dec_int16 0
  ARGS export;${mocap_data}/Eb015pi.c3d;--processor;dec;--storage;int16;-o;${mocap_out}/eb015-dec.c3d)
mocap_cli_test(export_dec_int16_check 0 ARGS info;--json;${mocap_out}/eb015-dec.c3d
  CHECKS "-DSTDOUT_REGEX=\"frames\": 450.*\"invalid_samples\": 226.*\"processor\": \"dec\".*\"storage\": \"int16\"")
set_tests_properties(cli.mocap.export_dec_int16_check PROPERTIES DEPENDS cli.mocap.export_dec_int16)
mocap_cli_test(export_mips_float 0
  ARGS export;${mocap_data}/MyCube.c3d;--processor;mips;-o;${mocap_out}/cube-mips.c3d)
mocap_cli_test(export_mips_float_check 0 ARGS info;--json;${mocap_out}/cube-mips.c3d
  CHECKS "-DSTDOUT_REGEX=\"points\": 14.*\"processor\": \"mips\".*\"storage\": \"float\"")
set_tests_properties(cli.mocap.export_mips_float_check PROPERTIES DEPENDS cli.mocap.export_mips_float)
mocap_cli_test(error_export_processor_for_csv 2
  ARGS export;${mocap_data}/MyCube.c3d;--processor;dec;-o;${mocap_out}/never2.csv
  CHECKS "-DSTDERR_REGEX=never2.csv: --processor, --storage and --scale apply to C3D output only" -DSTDERR_ONE_LINE=ON)
mocap_cli_test(info_c3d_rotations 0
  ARGS info;--json;${mocap_shared}/ezc3d-testFiles/C3DRotationExample.c3d
  NEEDS "${mocap_shared}/ezc3d-testFiles/C3DRotationExample.c3d"
  CHECKS "-DSTDOUT_REGEX=\"rotations\": {.*\"count\": 21.*\"invalid_samples\": 78.*\"labels\": \\[.*\"pelvis_4X4\".*\"rate\": 85.0.*\"samples\": 340")
mocap_cli_test(info_c3d_rotations_text 0
  ARGS info;${mocap_shared}/ezc3d-testFiles/C3DRotationExample.c3d
  NEEDS "${mocap_shared}/ezc3d-testFiles/C3DRotationExample.c3d"
  CHECKS "-DSTDOUT_REGEX=Rotations: 21 \\(4x4\\) at 85.0 Hz, 78 invalid samples")

# Marker CSV through the reader registry (header sniff): info and render open it.
# Marker facts (labels, frames, rate, gaps), not generic dataset facts; 226 invalid samples as
# in PROVENANCE (c3d 0.6.0), GAPS_EB015 gaps counted by tests/unit/Mocap/count_gaps.py.
set(GAPS_EB015 12)
mocap_cli_test(info_marker_csv 0 ARGS info;--json;${mocap_out}/eb015.csv
  CHECKS "-DSTDOUT_REGEX=\"first_frame\": 1,.*\"format\": \"marker-csv\".*\"frames\": 450.*\"gaps\": ${GAPS_EB015},.*\"invalid_samples\": 226.*\"labels\": \\[.*\"RFT1\".*\"markers\": \\[.*\"longest_gap\".*\"point_rate\": 50.0.*\"points\": 26")
set_tests_properties(cli.mocap.info_marker_csv PROPERTIES DEPENDS cli.mocap.export_csv)
mocap_cli_test(info_marker_csv_text 0 ARGS info;${mocap_out}/eb015.csv
  CHECKS "-DSTDOUT_REGEX=Format: marker CSV.*Points: 26.*Frames: 450 \\(1..450\\) at 50.0 Hz.*Labels: .*RFT1.*Gaps: ${GAPS_EB015} \\(226 invalid samples\\)")
set_tests_properties(cli.mocap.info_marker_csv_text PROPERTIES DEPENDS cli.mocap.export_csv)
# Another CSV is not taken for markers: with no other CSV reader in the build, info fails with
# the rule (with the geo CSV reader of Exploration it goes there: the unit test
# MarkerText.RegistryOpensMarkerCsvAndPassesOtherCsvOn covers both registration orders).
file(WRITE "${mocap_out}/not-markers.csv" "x,y,z\n1,2,3\n")
if(NOT TARGET Parallax::Exploration)
  mocap_cli_test(info_other_csv 2 ARGS info;${mocap_out}/not-markers.csv
    CHECKS "-DSTDERR_REGEX=not-markers.csv: cannot be read as Marker CSV.*: not a marker CSV" -DSTDERR_ONE_LINE=ON)
endif()
mocap_cli_test(render_marker_csv 0
  ARGS render;${mocap_out}/eb015.csv;--output;${mocap_out}/eb015-csv.png;--size;160x120
  CHECKS "-DEXPECT_FILE=${mocap_out}/eb015-csv.png")
set_tests_properties(cli.mocap.render_marker_csv PROPERTIES DEPENDS cli.mocap.export_csv)

# ezc3d (pinned 1.7.2 in the pyenv python3) reads our DEC/Intel, float/int16 and rotation files
# like the originals; skipped (exit 77) without ezc3d.
find_program(MOCAP_PYTHON3 python3)
if(MOCAP_PYTHON3)
  add_test(NAME cli.mocap.ezc3d_reads_our_files
    COMMAND "${MOCAP_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/ezc3d_roundtrip.py"
      "$<TARGET_FILE:parallax>" "${mocap_out}/ezc3d" "${PARALLAX_TEST_DATA_DIR}"
      "${PARALLAX_SHARED_DATA_DIR}")
  set_tests_properties(cli.mocap.ezc3d_reads_our_files PROPERTIES
    LABELS cli SKIP_RETURN_CODE 77 ENVIRONMENT "DISPLAY=" TIMEOUT 300)
endif()
