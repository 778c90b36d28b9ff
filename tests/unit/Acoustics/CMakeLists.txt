set(acoustics_test_sources TestHrtfSet.cxx TestHrtfAnalysis.cxx TestHrtfLookup.cxx
  TestConvolution.cxx TestBinauralRenderer.cxx TestCrosstalk.cxx TestSoundFile.cxx
  TestSoundScene.cxx TestDirectivity.cxx TestStreaming.cxx TestTrackedCrosstalk.cxx
  TestHeadTrackFile.cxx TestRenderPaths.cxx)
set(acoustics_test_libraries Parallax::Acoustics Parallax::Core VTK::CommonCore
  VTK::CommonDataModel)
# Head trajectories from motion-capture trials need the (optional) Kinematics module.
if(TARGET Parallax::Kinematics AND TARGET Parallax::Mocap)
  list(APPEND acoustics_test_sources TestHeadTrial.cxx)
  list(APPEND acoustics_test_libraries Parallax::Mocap Parallax::Kinematics)
endif()
parallax_add_gtest(AcousticsTests LABEL unit
  SOURCES ${acoustics_test_sources}
  LIBRARIES ${acoustics_test_libraries})
# Its own executable: it replaces the C allocator to count allocations in the audio path.
parallax_add_gtest(AcousticsRealtimeTests LABEL unit
  SOURCES TestRealtimeCrosstalk.cxx
  LIBRARIES Parallax::Acoustics Parallax::Core)
target_compile_definitions(AcousticsRealtimeTests PRIVATE
  PARALLAX_KEMAR_SOFA="/usr/share/libmysofa/MIT_KEMAR_normal_pinna.sofa")
target_compile_definitions(AcousticsTests PRIVATE
  PARALLAX_KEMAR_SOFA="/usr/share/libmysofa/MIT_KEMAR_normal_pinna.sofa")

# Real-time output through PortAudio into ALSA's file plugin: a "parallax_test" device that
# writes what it receives (float32, interleaved) to a file, configured for this test only.
set(alsa_dir "${CMAKE_BINARY_DIR}/Testing/Temporary/alsa")
file(MAKE_DIRECTORY "${alsa_dir}")
file(WRITE "${alsa_dir}/parallax-test.asoundrc" "pcm.parallax_test {
  type file
  slave.pcm \"null\"
  file \"${alsa_dir}/parallax_test.raw\"
  format \"raw\"
}
")
set(alsa_env "ALSA_CONFIG_PATH=/usr/share/alsa/alsa.conf:${alsa_dir}/parallax-test.asoundrc"
  "JACK_DEFAULT_SERVER=parallax-test-no-server")
if(EXISTS "/usr/share/alsa/alsa.conf")
  add_test(NAME acoustics.alsa_file_device
    COMMAND AcousticsTests --gtest_filter=AudioOutput.AlsaFileDeviceReceivesTheOfflineSamples)
  set_tests_properties(acoustics.alsa_file_device PROPERTIES LABELS unit TIMEOUT 120
    ENVIRONMENT "${alsa_env};PARALLAX_ALSA_TEST_RAW=${alsa_dir}/parallax_test.raw"
    FAIL_REGULAR_EXPRESSION "SKIPPED|Skipped")
endif()

# End-to-end tests of `parallax hrtf / binaural / ctc / info` (label cli).
set(acoustics_out "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-acoustics")
file(MAKE_DIRECTORY "${acoustics_out}")
set(kemar "/usr/share/libmysofa/MIT_KEMAR_normal_pinna.sofa")
set(noise "${PARALLAX_TEST_DATA_DIR}/Acoustics/noise-44k1.wav")
set(run_and_check "${CMAKE_SOURCE_DIR}/tests/cli/RunAndCheck.cmake")

# acoustics_cli_test(name RC n ARGS a;b;c [CHECKS extra -D options] [ENV VAR=value ...])
function(acoustics_cli_test name rc)
  cmake_parse_arguments(arg "" "" "ARGS;CHECKS;ENV" ${ARGN})
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:parallax>;${arg_ARGS}")
  add_test(NAME cli.acoustics.${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECT_RC=${rc} ${arg_CHECKS} -P "${run_and_check}")
  set_tests_properties(cli.acoustics.${name} PROPERTIES LABELS cli
    ENVIRONMENT "DISPLAY=;${arg_ENV}" TIMEOUT 120)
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
    # Real-time output: the ALSA file device plays the scene; an unknown device and (on a
    # machine without sound hardware) no device at all are one-line errors, never a hang.
    set(orbit "${PARALLAX_TEST_DATA_DIR}/Acoustics/orbit.parallax.json")
    if(EXISTS "/usr/share/alsa/alsa.conf")
      acoustics_cli_test(play_alsa_file_device 0
        ARGS auralize;${orbit};--play;--device;parallax_test ENV ${alsa_env}
        CHECKS "-DSTDOUT_REGEX=Playing 2 sources \\(headphones \\(binaural\\)\\) on 'parallax_test' \\(ALSA\\), 44100 Hz, block 128 frames \\(2\\.9[0-9]* ms\\), output latency [0-9.]+ ms, input latency 0 ms.*Played 345 blocks")
      acoustics_cli_test(play_ctc_alsa_file_device 0
        ARGS auralize;${orbit};--play;--ctc;--device;parallax_test ENV ${alsa_env}
        CHECKS "-DSTDOUT_REGEX=loudspeakers with crosstalk cancellation.*Played 361 blocks")
      acoustics_cli_test(list_devices 0 ARGS auralize;--list-devices ENV ${alsa_env}
        CHECKS "-DSTDOUT_REGEX=output device\\(s\\).*'parallax_test' \\(ALSA\\), .*latency low")
    endif()
    acoustics_cli_test(error_play_unknown_device 2
      ARGS auralize;${orbit};--play;--device;parallax-no-such-device
      CHECKS "-DSTDERR_REGEX=parallax: error: audio output: no (output device matches 'parallax-no-such-device'|sound output device)"
        -DSTDERR_ONE_LINE=ON)
    # Hermetic on any machine: an ALSA configuration that does not load means no device
    # (PortAudio itself would abort the process there).
    acoustics_cli_test(error_play_alsa_unconfigured 2 ARGS auralize;${orbit};--play
      ENV "ALSA_CONFIG_PATH=${alsa_dir}/no-such.asoundrc" "JACK_DEFAULT_SERVER=parallax-test-no-server"
      CHECKS "-DSTDERR_REGEX=audio output: no sound output device: ALSA's configuration does not load"
        -DSTDERR_ONE_LINE=ON)
    if(NOT EXISTS "/dev/snd")
      # No sound hardware here (containers, CI): the default device does not exist.
      acoustics_cli_test(error_play_no_device 2 ARGS auralize;${orbit};--play
        CHECKS "-DSTDERR_REGEX=audio output: no sound output device: PortAudio .* render to a file with --output instead"
          -DSTDERR_ONE_LINE=ON)
    endif()
    acoustics_cli_test(error_auralize_nothing_to_do 2 ARGS auralize;${orbit}
      CHECKS "-DSTDERR_REGEX=give --output FILE, --play, or both" -DSTDERR_ONE_LINE=ON)
    acoustics_cli_test(auralize_head_pose 0
      ARGS auralize;${PARALLAX_TEST_DATA_DIR}/Acoustics/head-pose.parallax.json;--head-pose;--output;${acoustics_out}/head-pose.wav
      CHECKS "-DSTDOUT_REGEX=22050 frames, 2 channels at 44100 Hz, 1 sources, headphones")
    acoustics_cli_test(error_no_head_pose 2 ARGS auralize;${orbit};--head-pose;--output;${acoustics_out}/x.wav
      CHECKS "-DSTDERR_REGEX=orbit.parallax.json: has no \"head_pose\" section" -DSTDERR_ONE_LINE=ON)
    acoustics_cli_test(auralize_ctc_untracked 0
      ARGS auralize;${orbit};--ctc;--no-track;--output;${acoustics_out}/orbit-ctc-fixed.wav
      CHECKS "-DSTDOUT_REGEX=crosstalk cancellation \\(not tracked\\)")
    if(TARGET Parallax::Kinematics)
      # The listener's head from a motion-capture trial (TRC), its head segment fitted.
      set(head_scene "${PARALLAX_TEST_DATA_DIR}/Acoustics/head-trial.parallax.json")
      set(head_trc "${PARALLAX_TEST_DATA_DIR}/Acoustics/head-turn.trc")
      acoustics_cli_test(auralize_head_trial 0
        ARGS auralize;${head_scene};--head-trial;${head_trc};--output;${acoustics_out}/head-trial.wav
        CHECKS "-DSTDOUT_REGEX=Head from .*head-turn.trc: segment of 4 markers fitted in 81 of 81 frames, mean RMS [0-9.e-]+ mm, orientation at the reference from LFHD/RFHD/LBHD/RBHD.*70560 frames, 2 channels at 44100 Hz, 1 sources, headphones")
      acoustics_cli_test(auralize_head_trial_ctc 0
        ARGS auralize;${head_scene};--head-trial;${head_trc};--head-segment;markers=LFHD,RFHD,RBHD;--head-facing;0;--ctc;--output;${acoustics_out}/head-trial-ctc.wav
        CHECKS "-DSTDOUT_REGEX=segment of 3 markers fitted in 81 of 81 frames.*upright, facing yaw 0.*loudspeakers with crosstalk cancellation")
      acoustics_cli_test(error_head_trial_marker 2
        ARGS auralize;${head_scene};--head-trial;${head_trc};--head-segment;markers=LFHD,RFHD,NOSE;--output;${acoustics_out}/x.wav
        CHECKS "-DSTDERR_REGEX=head-turn.trc: has no marker 'NOSE' of the head segment" -DSTDERR_ONE_LINE=ON)
      acoustics_cli_test(error_head_trial_segment 2
        ARGS auralize;${head_scene};--head-trial;${head_trc};--head-segment;markers=LFHD,RFHD;--output;${acoustics_out}/x.wav
        CHECKS "-DSTDERR_REGEX=--head-segment: a segment needs at least 3 markers" -DSTDERR_ONE_LINE=ON)
    endif()
    acoustics_cli_test(error_speakers 2 ARGS ctc;--speakers;30;--report;${acoustics_out}/r.json
      CHECKS "-DSTDERR_REGEX=--speakers: expected two" -DSTDERR_ONE_LINE=ON)
  endif()
  acoustics_cli_test(error_bad_sofa 2 ARGS hrtf;${run_and_check}
    CHECKS "-DSTDERR_REGEX=RunAndCheck.cmake: not a SOFA file" -DSTDERR_ONE_LINE=ON)
  acoustics_cli_test(error_missing_sofa 2 ARGS hrtf;${acoustics_out}/none.sofa
    CHECKS "-DSTDERR_REGEX=none.sofa: no such file" -DSTDERR_ONE_LINE=ON)
endif()
