parallax_add_gtest(AcousticsTests LABEL unit
  SOURCES TestHrtfSet.cxx TestHrtfAnalysis.cxx TestHrtfLookup.cxx TestConvolution.cxx
    TestBinauralRenderer.cxx TestCrosstalk.cxx TestSoundFile.cxx TestSoundScene.cxx
  LIBRARIES Parallax::Acoustics Parallax::Core VTK::CommonCore VTK::CommonDataModel)
target_compile_definitions(AcousticsTests PRIVATE
  PARALLAX_KEMAR_SOFA="/usr/share/libmysofa/MIT_KEMAR_normal_pinna.sofa")

# End-to-end tests of `parallax hrtf / binaural / ctc / info` (label cli).
set(acoustics_out "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-acoustics")
file(MAKE_DIRECTORY "${acoustics_out}")
set(kemar "/usr/share/libmysofa/MIT_KEMAR_normal_pinna.sofa")
set(noise "${PARALLAX_TEST_DATA_DIR}/Acoustics/noise-44k1.wav")
set(run_and_check "${CMAKE_SOURCE_DIR}/tests/cli/RunAndCheck.cmake")

# acoustics_cli_test(name RC n ARGS a;b;c [CHECKS extra -D options])
function(acoustics_cli_test name rc)
  cmake_parse_arguments(arg "" "" "ARGS;CHECKS" ${ARGN})
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:parallax>;${arg_ARGS}")
  add_test(NAME cli.acoustics.${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECT_RC=${rc} ${arg_CHECKS} -P "${run_and_check}")
  set_tests_properties(cli.acoustics.${name} PROPERTIES LABELS cli ENVIRONMENT "DISPLAY="
    TIMEOUT 120)
endfunction()

if(TARGET parallax)
  if(EXISTS "${kemar}")
    acoustics_cli_test(hrtf_text 0 ARGS hrtf;${kemar}
      CHECKS "-DSTDOUT_REGEX=Directions: 710, 512 taps at 44100 Hz.*ITD max: 0\\.7")
    acoustics_cli_test(hrtf_json_plot 0 ARGS hrtf;${kemar};--json;--plot;${acoustics_out}/itd.png
      CHECKS "-DSTDOUT_REGEX=\"directions\": 710.*\"ild_max_db\".*\"itd_max_ms\": 0\\.7.*\"taps\": 512"
        "-DEXPECT_FILE=${acoustics_out}/itd.png")
    acoustics_cli_test(info_sofa 0 ARGS info;${kemar} CHECKS "-DSTDOUT_REGEX=Directions: 710")
    acoustics_cli_test(binaural 0
      ARGS binaural;--hrtf;${kemar};--source;${noise};--azimuth;60;--elevation;10;--distance;2;--output;${acoustics_out}/binaural.wav
      CHECKS "-DSTDOUT_REGEX=binaural.wav: [0-9]+ frames, 2 channels at 44100 Hz")
    acoustics_cli_test(binaural_flac 0
      ARGS binaural;--source;${noise};--azimuth;-120;--output;${acoustics_out}/binaural.flac
      CHECKS "-DSTDOUT_REGEX=2 channels at 44100 Hz")
    acoustics_cli_test(ctc 0
      ARGS ctc;--hrtf;${kemar};--speakers;-30,30;--beta;1e-3;--report;${acoustics_out}/ctc.json;--plot;${acoustics_out}/ctc.png
      CHECKS "-DSTDOUT_REGEX=separation mean (6|7)[0-9]\\.[0-9]+ dB" "-DEXPECT_FILE=${acoustics_out}/ctc.png")
    acoustics_cli_test(error_bad_wav 2
      ARGS binaural;--source;${run_and_check};--azimuth;0;--output;${acoustics_out}/x.wav
      CHECKS "-DSTDERR_REGEX=RunAndCheck.cmake: not a readable sound file" -DSTDERR_ONE_LINE=ON)
    acoustics_cli_test(error_output_folder 2
      ARGS binaural;--source;${noise};--azimuth;0;--output;/no/such/folder/x.wav
      CHECKS "-DSTDERR_REGEX=output folder does not exist" -DSTDERR_ONE_LINE=ON)
    acoustics_cli_test(error_output_type 2
      ARGS binaural;--source;${noise};--azimuth;0;--output;${acoustics_out}/x.mp3
      CHECKS "-DSTDERR_REGEX=x.mp3: unsupported sound file type" -DSTDERR_ONE_LINE=ON)
    acoustics_cli_test(auralize 0
      ARGS auralize;${PARALLAX_TEST_DATA_DIR}/Acoustics/orbit.parallax.json;--output;${acoustics_out}/orbit.wav
      CHECKS "-DSTDOUT_REGEX=44100 frames, 2 channels at 44100 Hz, 2 sources, headphones")
    acoustics_cli_test(auralize_ctc 0
      ARGS auralize;${PARALLAX_TEST_DATA_DIR}/Acoustics/orbit.parallax.json;--output;${acoustics_out}/orbit-ctc.flac;--ctc
      CHECKS "-DSTDOUT_REGEX=2 sources, loudspeakers with crosstalk cancellation")
    acoustics_cli_test(error_auralize_no_sounds 2
      ARGS auralize;${CMAKE_SOURCE_DIR}/data/demo/demo.parallax.json;--output;${acoustics_out}/x.wav
      CHECKS "-DSTDERR_REGEX=demo.parallax.json: has no \"sounds\" section" -DSTDERR_ONE_LINE=ON)
    acoustics_cli_test(error_speakers 2 ARGS ctc;--speakers;30;--report;${acoustics_out}/r.json
      CHECKS "-DSTDERR_REGEX=--speakers: expected two" -DSTDERR_ONE_LINE=ON)
  endif()
  acoustics_cli_test(error_bad_sofa 2 ARGS hrtf;${run_and_check}
    CHECKS "-DSTDERR_REGEX=RunAndCheck.cmake: not a SOFA file" -DSTDERR_ONE_LINE=ON)
  acoustics_cli_test(error_missing_sofa 2 ARGS hrtf;${acoustics_out}/none.sofa
    CHECKS "-DSTDERR_REGEX=none.sofa: no such file" -DSTDERR_ONE_LINE=ON)
endif()
