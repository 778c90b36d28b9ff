# Unit tests of Parallax::Kinematics (segment fitting, joint angles, gap filling,
# triangulation, blobs, calibration) and the end-to-end tests of `parallax fit` and
# `parallax triangulate`.
find_package(OpenCV REQUIRED COMPONENTS core calib3d)
find_package(Eigen3 REQUIRED NO_MODULE)
parallax_add_gtest(KinematicsTests LABEL unit
  SOURCES TestRigidFit.cxx TestSegmentFitter.cxx TestCardanAngles.cxx TestGapFilling.cxx
    TestTriangulation.cxx TestSharedTrials.cxx TestSegmentAxesSource.cxx TestReconstruction.cxx
    TestTracking.cxx
  LIBRARIES Parallax::Kinematics Parallax::Mocap Parallax::Core nlohmann_json::nlohmann_json
    VTK::CommonTransforms VTK::CommonMath VTK::CommonDataModel opencv_core opencv_calib3d Eigen3::Eigen)

# End-to-end tests of the real executable (label cli).
set(kin_out "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-kinematics")
file(MAKE_DIRECTORY "${kin_out}")
set(kin_data "${PARALLAX_TEST_DATA_DIR}/Kinematics")
set(kin_mocap "${PARALLAX_SHARED_DATA_DIR}/mocap")
set(kin_calib "${PARALLAX_SHARED_DATA_DIR}/datasets/calibration")

# kinematics_cli_test(name rc ARGS a;b;c [CHECKS -D...] [SHARED]): SHARED tests need the shared
# data folder and are skipped (exit 77 is not used: they are simply not added) without it.
function(kinematics_cli_test name rc)
  cmake_parse_arguments(arg "SHARED" "" "ARGS;CHECKS" ${ARGN})
  if(arg_SHARED AND NOT EXISTS "${PARALLAX_SHARED_DATA_DIR}")
    return()
  endif()
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:parallax>;${arg_ARGS}")
  add_test(NAME cli.kinematics.${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECT_RC=${rc} ${arg_CHECKS}
      -P "${CMAKE_SOURCE_DIR}/tests/cli/RunAndCheck.cmake")
  set_tests_properties(cli.kinematics.${name} PROPERTIES LABELS cli ENVIRONMENT "DISPLAY="
    TIMEOUT 120)
endfunction()

set(kin_header "frame,time,segment,valid,degenerate,n_markers,r00,r01,r02,r10,r11,r12,r20,r21,r22,px,py,pz,rms\n")
# OpenSim subject01: 151 frames x 5 segments; frame 1 of the right thigh has the shared Kabsch
# vector's rms 0.16015 mm.
kinematics_cli_test(fit_opensim 0 SHARED
  ARGS fit;--static;${kin_mocap}/opensim-models/subject01_static.trc;--dynamic;${kin_mocap}/opensim-models/subject01_walk1.trc;--segments;${kin_data}/opensim_legs.segments.json;--output;${kin_out}/opensim.csv;--json;--joints-output;${kin_out}/opensim-joints.csv
  CHECKS "-DOUTPUT_FILE=${kin_out}/opensim.csv" -DOUTPUT_LINES=756
    "-DOUTPUT_REGEX=^${kin_header}1,0,r_thigh,1,0,3,0\\.977185[0-9]*,0\\.14168[0-9]*,[^\n]*,0\\.16015[0-9]*\n"
    "-DSTDOUT_REGEX=\"valid_frames\": 151")
# BTK sample28 (C3D, float, BTS quirks): invalid frames leave the pose cells empty.
kinematics_cli_test(fit_btk 0 SHARED
  ARGS fit;--static;${kin_mocap}/BTKData/standing.C3D;--dynamic;${kin_mocap}/BTKData/dynamic.C3D;--segments;${kin_data}/btk_sample28.segments.json;-o;${kin_out}/btk.csv
  CHECKS "-DOUTPUT_FILE=${kin_out}/btk.csv" -DOUTPUT_LINES=1481
    "-DOUTPUT_REGEX=\n[0-9]+,[0-9.]+,pelvis,0,0,[0-2],,,,,,,,,,,,,\n"
    "-DSTDERR_REGEX=segment-frames had fewer than 3 usable markers")
kinematics_cli_test(fit_missing_marker 2 SHARED
  ARGS fit;--static;${kin_mocap}/opensim-models/subject01_static.trc;--dynamic;${kin_mocap}/opensim-models/subject01_walk1.trc;--segments;${kin_data}/btk_sample28.segments.json;-o;${kin_out}/never.csv
  CHECKS "-DSTDERR_REGEX=subject01_static.trc: segment 'pelvis': marker 'r asis' is not in the trial"
    -DSTDERR_ONE_LINE=ON "-DNO_OUTPUT_FILE=${kin_out}/never.csv")
kinematics_cli_test(fit_truncated 2 SHARED
  ARGS fit;--static;${kin_mocap}/BTKData/Empty.c3d;--dynamic;${kin_mocap}/BTKData/dynamic.C3D;--segments;${kin_data}/btk_sample28.segments.json;-o;${kin_out}/never.csv
  CHECKS "-DSTDERR_REGEX=Empty.c3d" -DSTDERR_ONE_LINE=ON "-DNO_OUTPUT_FILE=${kin_out}/never.csv")
kinematics_cli_test(fit_bad_segments 2
  ARGS fit;--static;${kin_data}/ring4.cameras.yml;--dynamic;${kin_data}/ring4.cameras.yml;--segments;${kin_data}/ring4.observations.csv;-o;${kin_out}/never.csv
  CHECKS "-DSTDERR_REGEX=ring4.observations.csv: not valid JSON" -DSTDERR_ONE_LINE=ON)

# A four-camera ring with known points (written by makeRingRig/observePoint, see README.md).
kinematics_cli_test(triangulate_ring 0
  ARGS triangulate;--cameras;${kin_data}/ring4.cameras.yml;--observations;${kin_data}/ring4.observations.csv;--output;${kin_out}/ring4.csv;--json
  CHECKS "-DOUTPUT_FILE=${kin_out}/ring4.csv" -DOUTPUT_LINES=7
    "-DOUTPUT_REGEX=\n1,M2,250(\\.0000[0-9]*)?,-120(\\.0000[0-9]*)?,1500(\\.0000[0-9]*)?,4,[0-9.e-]+,[0-9.e-]+\n.*\n2,M3,,,,1,,\n"
    "-DSTDOUT_REGEX=\"valid\": 5"
    "-DSTDERR_REGEX=1 points could not be triangulated")
kinematics_cli_test(triangulate_bad_camera 2
  ARGS triangulate;--cameras;${kin_data}/opensim_legs.segments.json;--observations;${kin_data}/ring4.observations.csv;-o;${kin_out}/never.csv
  CHECKS "-DSTDERR_REGEX=opensim_legs.segments.json: " -DSTDERR_ONE_LINE=ON
    "-DNO_OUTPUT_FILE=${kin_out}/never.csv")
kinematics_cli_test(triangulate_bad_observations 2
  ARGS triangulate;--cameras;${kin_data}/ring4.cameras.yml;--observations;${kin_data}/opensim_legs.segments.json;-o;${kin_out}/never.csv
  CHECKS "-DSTDERR_REGEX=opensim_legs.segments.json: line 1: expected the header" -DSTDERR_ONE_LINE=ON)
kinematics_cli_test(calibrate_stereo 0 SHARED
  ARGS calibrate;${kin_calib}/left01.jpg;${kin_calib}/left02.jpg;${kin_calib}/left03.jpg;${kin_calib}/left04.jpg;${kin_calib}/left05.jpg;--right;${kin_calib}/right01.jpg;${kin_calib}/right02.jpg;${kin_calib}/right03.jpg;${kin_calib}/right04.jpg;${kin_calib}/right05.jpg;--square;25;-o;${kin_out}/stereo.yml;--json
  CHECKS "-DOUTPUT_FILE=${kin_out}/stereo.yml" "-DOUTPUT_REGEX=cameras:.*name: left.*name: right"
    "-DSTDOUT_REGEX=\"used\": 5")
kinematics_cli_test(calibrate_bad_board 2 SHARED
  ARGS calibrate;${kin_calib}/left01.jpg;--board;9by6;-o;${kin_out}/never.yml
  CHECKS "-DSTDERR_REGEX=--board: expected COLUMNSxROWS" -DSTDERR_ONE_LINE=ON)
kinematics_cli_test(fit_reference_pose_not_rotation 2 SHARED
  ARGS fit;--static;${kin_mocap}/opensim-models/subject01_static.trc;--dynamic;${kin_mocap}/opensim-models/subject01_walk1.trc;--segments;${kin_data}/opensim_legs.segments.json;-o;${kin_out}/never.csv;--reference-pose;1,0,0,0,1,0,0,0,-1,0,0,0
  CHECKS "-DSTDERR_REGEX=subject01_static.trc: segment 'r_thigh': R_ref is not a rotation matrix"
    -DSTDERR_ONE_LINE=ON "-DNO_OUTPUT_FILE=${kin_out}/never.csv")
# With R_ref = I and p_ref = (100, 0, 0) the local coordinates shift by -100 mm in x, so every
# fitted p is the default's plus R (100, 0, 0): frame 1 of the right thigh gets
# px = -84.48872 + 100 * 0.97719 = 13.22985.
kinematics_cli_test(fit_reference_pose 0 SHARED
  ARGS fit;--static;${kin_mocap}/opensim-models/subject01_static.trc;--dynamic;${kin_mocap}/opensim-models/subject01_walk1.trc;--segments;${kin_data}/opensim_legs.segments.json;-o;${kin_out}/refpose.csv;--reference-pose;1,0,0,0,1,0,0,0,1,100,0,0
  CHECKS "-DOUTPUT_FILE=${kin_out}/refpose.csv"
    "-DOUTPUT_REGEX=\n1,0,r_thigh,1,0,3,0\\.977185[0-9]*,[^\n]*,13\\.22985[0-9]*,[^\n]*,0\\.16015[0-9]*\n")
kinematics_cli_test(fit_bad_reference_pose 2 SHARED
  ARGS fit;--static;${kin_mocap}/opensim-models/subject01_static.trc;--dynamic;${kin_mocap}/opensim-models/subject01_walk1.trc;--segments;${kin_data}/opensim_legs.segments.json;-o;${kin_out}/never.csv;--reference-pose;1,0,0
  CHECKS "-DSTDERR_REGEX=--reference-pose: expected 12" -DSTDERR_ONE_LINE=ON)

# `parallax fill` on gaps_dynamic.markers.csv (a rotating 4-marker cluster and a marker L on a
# straight line, see tests/data/Kinematics/README.md): T2 is missing in frames 6-10 and comes
# back exactly from the rigid fill; L's 3-frame gap (frames 11-13) is filled exactly by the
# spline (a straight line); its trailing gap (frames 18-20) stays empty.
kinematics_cli_test(fill_rigid_and_spline 0
  ARGS fill;${kin_data}/gaps_dynamic.markers.csv;--static;${kin_data}/gaps_static.markers.csv;--segments;${kin_data}/gaps.segments.json;--max-gap;5;-o;${kin_out}/filled.csv;--json
  CHECKS "-DOUTPUT_FILE=${kin_out}/filled.csv"
    "-DOUTPUT_REGEX=\n8,0\\.07[0-9]*,[^,]*,[^,]*,[^,]*,188\\.114[0-9]*,90\\.254[0-9]*,880(\\.0+)?,[^\n]*\n.*\n12,[^\n]*,110(\\.0+)?,-22(\\.0+)?,5(\\.0+)?\n.*\n20,[^\n]*,,,\n"
    "-DSTDOUT_REGEX=\"rigid_filled\": 5.*\"spline_filled\": 3.*\"still_missing\": 3")
kinematics_cli_test(fill_nothing_to_do 2
  ARGS fill;${kin_data}/gaps_dynamic.markers.csv;-o;${kin_out}/never.csv
  CHECKS "-DSTDERR_REGEX=nothing to do" -DSTDERR_ONE_LINE=ON)
kinematics_cli_test(fill_bad_output 2
  ARGS fill;${kin_data}/gaps_dynamic.markers.csv;--max-gap;3;-o;${kin_out}/never.xyz
  CHECKS "-DSTDERR_REGEX=never.xyz: unsupported output type '.xyz'" -DSTDERR_ONE_LINE=ON)
kinematics_cli_test(triangulate_empty_cameras 2 SHARED
  ARGS triangulate;--cameras;${kin_mocap}/BTKData/Empty.c3d;--observations;${kin_data}/ring4.observations.csv;-o;${kin_out}/never.csv
  CHECKS "-DSTDERR_REGEX=Empty.c3d: empty file" -DSTDERR_ONE_LINE=ON)

# Optical reconstruction from images: three cameras (ring3.cameras.yml) see eight markers
# (rendered, tests/data/Kinematics/README.md); every blob is matched, all 8 points come back
# within 1 mm, e.g. (500, 300, 1200), the largest x (point 8).
kinematics_cli_test(reconstruct_images 0
  ARGS reconstruct;--cameras;${kin_data}/ring3.cameras.yml;--images;${kin_data}/ring3_cam0.png;${kin_data}/ring3_cam1.png;${kin_data}/ring3_cam2.png;-o;${kin_out}/ring3.csv;--blobs-output;${kin_out}/ring3-blobs.csv;--json
  CHECKS "-DOUTPUT_FILE=${kin_out}/ring3.csv" -DOUTPUT_LINES=9
    "-DOUTPUT_REGEX=^frame,point,x,y,z,views,reprojection_rms,reprojection_max,cameras,possible_ghost,track\n.*\n1,8,(499\\.[0-9]*|500(\\.[0-9]*)?),(299\\.[0-9]*|300(\\.[0-9]*)?),(1199\\.[0-9]*|1200(\\.[0-9]*)?),3,[^\n]*,cam0;cam1;cam2,0,\n"
    "-DSTDOUT_REGEX=\"points\": 8.*\"unused_blobs\": 0")
# The blob list written above reconstructs to the same points.
kinematics_cli_test(reconstruct_blobs 0
  ARGS reconstruct;--cameras;${kin_data}/ring3.cameras.yml;--blobs;${kin_out}/ring3-blobs.csv;-o;${kin_out}/ring3-from-blobs.csv;--json
  CHECKS "-DOUTPUT_FILE=${kin_out}/ring3-from-blobs.csv" -DOUTPUT_LINES=9
    "-DSTDOUT_REGEX=\"blobs\": 24.*\"points\": 8")
set_tests_properties(cli.kinematics.reconstruct_blobs PROPERTIES DEPENDS cli.kinematics.reconstruct_images)
# A sequence (tests/data/Kinematics/sequence.blobs.csv, written by MarkerTracking's generator:
# six markers on circles seen by four cameras over 40 frames, marker C hidden in frames 16-18):
# per-frame reconstruction, tracking and labelling from reference.csv (the frame-1 positions),
# written as a C3D trial that `info` and `export` read: 6 labelled tracks, C with 37 frames.
kinematics_cli_test(reconstruct_sequence 0
  ARGS reconstruct;--cameras;${kin_data}/ring4.cameras.yml;--blobs;${kin_data}/sequence.blobs.csv;-o;${kin_out}/sequence.csv;--trial;${kin_out}/sequence.c3d;--labels;${kin_data}/sequence.reference.csv;--max-distance;15;--rate;120;--json
  CHECKS "-DOUTPUT_FILE=${kin_out}/sequence.csv" -DOUTPUT_LINES=238
    "-DOUTPUT_REGEX=\n16,[1-5],[^\n]*,0,[ABDEF]\n"
    "-DSTDOUT_REGEX=\"possible_ghosts\": 0.*\"tracking\": {.*\"dropped_tracks\": 0.*\"labelled\": 6.*\"tracks\": \\[.*\"first_frame\": 1,.*\"frames\": 37,[^}]*\"label\": \"C\"")
kinematics_cli_test(reconstruct_sequence_info 0 ARGS info;--json;${kin_out}/sequence.c3d
  CHECKS "-DSTDOUT_REGEX=\"frames\": 40.*\"labels\": \\[[^]]*\"A\",[^]]*\"F\"[^]]*\].*\"point_rate\": 120.0.*\"points\": 6")
set_tests_properties(cli.kinematics.reconstruct_sequence_info PROPERTIES
  DEPENDS cli.kinematics.reconstruct_sequence)
kinematics_cli_test(reconstruct_sequence_trc 0
  ARGS reconstruct;--cameras;${kin_data}/ring4.cameras.yml;--blobs;${kin_data}/sequence.blobs.csv;-o;${kin_out}/sequence2.csv;--trial;${kin_out}/sequence.trc;--max-distance;15
  CHECKS "-DOUTPUT_FILE=${kin_out}/sequence.trc"
    "-DOUTPUT_REGEX=NumFrames\tNumMarkers[^\n]*\n100\t100\t40\t6\tmm.*T1\t\t\tT2\t\t\tT3\t\t\tT4\t\t\tT5\t\t\tT6")
# Two markers on one epipolar plane of cam0 and cam1 (ghosts.blobs.csv, same generator): with
# --min-views 2 both accepted points are flagged (here both are in fact ghosts, neither true
# marker is found) and a warning names the count; the default (3 views with 4 cameras) accepts none.
kinematics_cli_test(reconstruct_ghosts 0
  ARGS reconstruct;--cameras;${kin_data}/ring4.cameras.yml;--blobs;${kin_data}/ghosts.blobs.csv;-o;${kin_out}/ghosts.csv;--min-views;2;--tolerance;0.5;--json
  CHECKS "-DOUTPUT_FILE=${kin_out}/ghosts.csv" -DOUTPUT_LINES=3 "-DOUTPUT_REGEX=\n1,1,[^\n]*,2,[^\n]*,cam0;cam1,1,\n1,2,[^\n]*,cam0;cam1,1,\n"
    "-DSTDOUT_REGEX=\"possible_ghosts\": 2" "-DSTDERR_REGEX=2 points have two views only and a rival pairing")
kinematics_cli_test(reconstruct_ghosts_three_views 0
  ARGS reconstruct;--cameras;${kin_data}/ring4.cameras.yml;--blobs;${kin_data}/ghosts.blobs.csv;-o;${kin_out}/ghosts3.csv;--tolerance;0.5;--json
  CHECKS "-DOUTPUT_FILE=${kin_out}/ghosts3.csv" -DOUTPUT_LINES=1 "-DSTDOUT_REGEX=\"points\": 0,.*\"possible_ghosts\": 0")
kinematics_cli_test(reconstruct_bad_trial 2
  ARGS reconstruct;--cameras;${kin_data}/ring4.cameras.yml;--blobs;${kin_data}/sequence.blobs.csv;-o;${kin_out}/never.csv;--trial;${kin_out}/never.xyz
  CHECKS "-DSTDERR_REGEX=never.xyz: the trial must be .c3d, .trc or .csv" -DSTDERR_ONE_LINE=ON "-DNO_OUTPUT_FILE=${kin_out}/never.csv")
kinematics_cli_test(reconstruct_wrong_image_count 2
  ARGS reconstruct;--cameras;${kin_data}/ring3.cameras.yml;--images;${kin_data}/ring3_cam0.png;-o;${kin_out}/never.csv
  CHECKS "-DSTDERR_REGEX=--images: 1 images for 3 cameras" -DSTDERR_ONE_LINE=ON "-DNO_OUTPUT_FILE=${kin_out}/never.csv")
kinematics_cli_test(reconstruct_bad_blobs 2
  ARGS reconstruct;--cameras;${kin_data}/ring3.cameras.yml;--blobs;${kin_data}/dlt_object.csv;-o;${kin_out}/never.csv
  CHECKS "-DSTDERR_REGEX=dlt_object.csv: line 1: expected the header 'frame,camera,u,v'" -DSTDERR_ONE_LINE=ON)

# DLT calibration of a four-camera rig from an 18-point 3-D object (exact projections into the
# distortion-free ring of makeRingRig): the centres come back, cam0 at (3000, 0, 2000), f = 1400.
kinematics_cli_test(calibrate_dlt_rig 0
  ARGS calibrate;--object;${kin_data}/dlt_object.csv;--observations;${kin_data}/dlt_observations.csv;--image-size;1280x1024;-o;${kin_out}/dlt.yml;--json
  CHECKS "-DOUTPUT_FILE=${kin_out}/dlt.yml" "-DOUTPUT_REGEX=cameras:.*name: cam0.*name: cam1.*name: cam2.*name: cam3"
    "-DSTDOUT_REGEX=\"camera_matrix\": \\[[ \n]*(1399\\.9999[0-9]*|1400(\\.0000[0-9]*)?),.*\"centre\": \\[[ \n]*(2999\\.9999[0-9]*|3000(\\.0000[0-9]*)?),[ \n]*-?([0-9.]+e-(0[5-9]|[1-9][0-9])|0\\.0000[0-9]*|0(\\.0)?),[ \n]*(1999\\.9999[0-9]*|2000(\\.0000[0-9]*)?)[ \n]*\\].*\"method\": \"dlt\"")
# The calibrated rig triangulates the ring4 observations' geometry: reconstructing the object
# through it is checked in the unit tests; here the refinement runs end to end.
kinematics_cli_test(calibrate_dlt_refine 0
  ARGS calibrate;--object;${kin_data}/dlt_object.csv;--observations;${kin_data}/dlt_observations.csv;--image-size;1280x1024;--refine;-o;${kin_out}/dlt-refined.yml;--json
  CHECKS "-DOUTPUT_FILE=${kin_out}/dlt-refined.yml" "-DSTDOUT_REGEX=\"method\": \"dlt\\+opencv\"")
kinematics_cli_test(calibrate_dlt_missing 2
  ARGS calibrate;--object;${kin_data}/dlt_object.csv;-o;${kin_out}/never.yml
  CHECKS "-DSTDERR_REGEX=needs both --object and --observations" -DSTDERR_ONE_LINE=ON)
kinematics_cli_test(calibrate_dlt_unknown_point 2
  ARGS calibrate;--object;${kin_data}/dlt_object.csv;--observations;${kin_data}/ring4.observations.csv;-o;${kin_out}/never.yml
  CHECKS "-DSTDERR_REGEX=ring4.observations.csv: line 2: point 'M1' is not in" -DSTDERR_ONE_LINE=ON)
