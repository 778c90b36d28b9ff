find_package(CGAL REQUIRED)
parallax_add_gtest(CollisionTests LABEL unit
  SOURCES TestCollisionNarrowPhase.cxx TestCollisionBroadPhase.cxx TestCollisionMeshFile.cxx
    TestCollisionSimulation.cxx TestCollisionFilter.cxx TestCollisionTimeCritical.cxx
    TestCollisionTimeOfImpact.cxx TestCollisionResponse.cxx TestCollisionScene.cxx
  LIBRARIES Parallax::Collision Parallax::Core CGAL::CGAL VTK::CommonDataModel VTK::FiltersSources)
target_include_directories(CollisionTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")

# End-to-end tests of `parallax collide` and `parallax simulate` (label cli).
set(collision_out "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-collision")
file(MAKE_DIRECTORY "${collision_out}")
set(collision_data "${PARALLAX_TEST_DATA_DIR}/Collision")
set(collision_script "${CMAKE_SOURCE_DIR}/tests/cli/RunAndCheck.cmake")

# collision_cli_test(name RC n ARGS a;b;c [CHECKS -D options])
function(collision_cli_test name rc)
  cmake_parse_arguments(arg "" "" "ARGS;CHECKS" ${ARGN})
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:parallax>;${arg_ARGS}")
  add_test(NAME cli.collision.${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECT_RC=${rc} ${arg_CHECKS}
      -P "${collision_script}")
  set_tests_properties(cli.collision.${name} PROPERTIES LABELS cli ENVIRONMENT "DISPLAY=" TIMEOUT 120)
endfunction()

set(pose_header "i,tx,ty,tz,r00,r01,r02,r10,r11,r12,r20,r21,r22")
# CGAL's expected answers: tetra1 meets reference_tetrahedron, not tetra4.
collision_cli_test(collide_tetra 0
  ARGS collide;${collision_data}/tetra1.off;${collision_data}/reference_tetrahedron.off
  CHECKS "-DSTDOUT_REGEX=^i,collide,pairs,contained\n0,1,[1-9][0-9]*,0\n$")
collision_cli_test(collide_tetra_apart_json 0
  ARGS collide;${collision_data}/tetra1.off;${collision_data}/tetra4.off;--json
  CHECKS "-DSTDOUT_REGEX=\"collide\": 0,.*\"contained\": 0,.*\"i\": 0,.*\"pairs\": 0")
# A unit box moved by three poses against a big box: inside (contained), crossing the wall
# (x = 9.5: four faces of the small box cut the big box's x = 10 face), far away.
collision_cli_test(collide_write_unit 0
  ARGS collide;${collision_out}/unit.off;${collision_out}/unit.off
  CHECKS "-DKEEP_FILE=${collision_out}/unit.off"
    "-DKEEP_CONTENT=OFF\n8 12 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n3 0 2 3\n3 0 3 1\n3 4 5 7\n3 4 7 6\n3 0 1 5\n3 0 5 4\n3 2 6 7\n3 2 7 3\n3 0 4 6\n3 0 6 2\n3 1 3 7\n3 1 7 5\n"
    "-DSTDOUT_REGEX=0,1,[1-9][0-9]*,0")
collision_cli_test(collide_write_big 0
  ARGS collide;${collision_out}/big.off;${collision_out}/big.off;--json
  CHECKS "-DKEEP_FILE=${collision_out}/big.off"
    "-DKEEP_CONTENT=OFF\n8 12 0\n-10 -10 -10\n10 -10 -10\n-10 10 -10\n10 10 -10\n-10 -10 10\n10 -10 10\n-10 10 10\n10 10 10\n3 0 2 3\n3 0 3 1\n3 4 5 7\n3 4 7 6\n3 0 1 5\n3 0 5 4\n3 2 6 7\n3 2 7 3\n3 0 4 6\n3 0 6 2\n3 1 3 7\n3 1 7 5\n"
    "-DSTDOUT_REGEX=\"collide\": 1")
collision_cli_test(collide_poses_containment 0
  ARGS collide;${collision_out}/unit.off;${collision_out}/big.off;--poses;${collision_out}/poses.csv
  CHECKS "-DKEEP_FILE=${collision_out}/poses.csv"
    "-DKEEP_CONTENT=${pose_header}\n0,0,0,0,1,0,0,0,1,0,0,0,1\n1,9.5,0,0,1,0,0,0,1,0,0,0,1\n2,50,0,0,0,-1,0,1,0,0,0,0,1\n"
    "-DSTDOUT_REGEX=^i,collide,pairs,contained\n0,1,0,1\n1,1,[1-9][0-9]*,0\n2,0,0,0\n$")
set_tests_properties(cli.collision.collide_poses_containment PROPERTIES
  DEPENDS "cli.collision.collide_write_unit;cli.collision.collide_write_big")
collision_cli_test(collide_env_rob 0
  ARGS collide;${collision_data}/env.obj;${collision_data}/rob.obj;--poses;${collision_out}/envrob.csv;--json
  CHECKS "-DKEEP_FILE=${collision_out}/envrob.csv"
    "-DKEEP_CONTENT=${pose_header}\n7,0,0,0,1,0,0,0,1,0,0,0,1\n8,5000,5000,5000,1,0,0,0,1,0,0,0,1\n"
    "-DSTDOUT_REGEX=\"collide\": 1,.*\"i\": 7,.*\"pairs\": [1-9][0-9]*.*\"collide\": 0,.*\"i\": 8,.*\"pairs\": 0")

# Errors: exit 2 and one line naming the file and the reason.
collision_cli_test(error_collide_missing 2
  ARGS collide;/no/such/a.off;${collision_data}/tetra1.off
  CHECKS "-DSTDERR_REGEX=/no/such/a.off: no such file" -DSTDERR_ONE_LINE=ON)
collision_cli_test(error_collide_nan 2
  ARGS collide;${collision_out}/nan.off;${collision_data}/tetra1.off
  CHECKS "-DKEEP_FILE=${collision_out}/nan.off" "-DKEEP_CONTENT=OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"
    "-DSTDERR_REGEX=nan.off: point 1 has a NaN or infinite coordinate" -DSTDERR_ONE_LINE=ON)
collision_cli_test(error_collide_empty 2
  ARGS collide;${collision_out}/empty.obj;${collision_data}/tetra1.off
  CHECKS "-DKEEP_FILE=${collision_out}/empty.obj" "-DKEEP_CONTENT=# no faces\nv 0 0 0\n"
    "-DSTDERR_REGEX=empty.obj: the mesh has no triangles" -DSTDERR_ONE_LINE=ON)
collision_cli_test(error_collide_unreadable 2
  ARGS collide;${collision_out}/garbage.off;${collision_data}/tetra1.off
  CHECKS "-DKEEP_FILE=${collision_out}/garbage.off" "-DKEEP_CONTENT=OFF\n3 1 0\n0 0\n"
    "-DSTDERR_REGEX=garbage.off: line 3: expected three coordinates" -DSTDERR_ONE_LINE=ON)
collision_cli_test(error_poses_header 2
  ARGS collide;${collision_data}/tetra1.off;${collision_data}/tetra4.off;--poses;${collision_out}/badheader.csv
  CHECKS "-DKEEP_FILE=${collision_out}/badheader.csv" "-DKEEP_CONTENT=i,x,y,z\n0,0,0,0\n"
    "-DSTDERR_REGEX=badheader.csv: line 1: expected the header" -DSTDERR_ONE_LINE=ON)
collision_cli_test(error_poses_not_rotation 2
  ARGS collide;${collision_data}/tetra1.off;${collision_data}/tetra4.off;--poses;${collision_out}/scaled.csv
  CHECKS "-DKEEP_FILE=${collision_out}/scaled.csv"
    "-DKEEP_CONTENT=${pose_header}\n0,0,0,0,2,0,0,0,1,0,0,0,1\n"
    "-DSTDERR_REGEX=scaled.csv: line 2: R is not a rotation" -DSTDERR_ONE_LINE=ON)
collision_cli_test(error_poses_short_row 2
  ARGS collide;${collision_data}/tetra1.off;${collision_data}/tetra4.off;--poses;${collision_out}/short.csv
  CHECKS "-DKEEP_FILE=${collision_out}/short.csv" "-DKEEP_CONTENT=${pose_header}\n0,1,2\n"
    "-DSTDERR_REGEX=short.csv: line 2: expected 13 values, found 3" -DSTDERR_ONE_LINE=ON)

# simulate: the time-critical loop on a generated scene.
collision_cli_test(simulate_exact 0
  ARGS simulate;--objects;200;--broadphase;octree;--steps;10
  CHECKS "-DSTDOUT_REGEX=objects: 200\nbroad phase: octree\nscheduling: queue\nbudget: none.*pairs tested: [1-9][0-9]*\ncollisions found: [0-9]+ \\(still maybe at the deadline: 0\\)")
collision_cli_test(simulate_budget_json 0
  ARGS simulate;--objects;500;--broadphase;sap;--budget-ms;16;--steps;10;--json
  CHECKS "-DSTDOUT_REGEX=\"broadphase\": \"sap\".*\"budget_ms\": 16.0.*\"frames\": 10.*\"pairs_tested\": [1-9][0-9]*,.*\"retested_after_maybe\": [0-9]+,")
# --keep-budget: a budget no frame can meet slows the simulation instead (ratio below 1).
collision_cli_test(simulate_keep_budget_json 0
  ARGS simulate;--objects;1000;--budget-ms;0.01;--keep-budget;--steps;5;--json
  CHECKS "-DSTDOUT_REGEX=\"keep_budget\": true,.*\"simulated_time_ratio\": 0\\.[0-9]+,.*\"simulated_time_ratio_min\": 0\\.[0-9]+,")
collision_cli_test(error_simulate_keep_budget 2
  ARGS simulate;--objects;10;--keep-budget
  CHECKS "-DSTDERR_REGEX=--keep-budget needs --budget-ms" -DSTDERR_ONE_LINE=ON)
# Staggered horizons: one queue build, then boxes renewed one by one; --stagger 0 rebuilds.
collision_cli_test(simulate_staggered_json 0
  ARGS simulate;--objects;300;--steps;40;--json
  CHECKS "-DSTDOUT_REGEX=\"horizon_renewals\": [1-9][0-9]*,.*\"queue_rebuilds\": 1,.*\"stagger\": 0.9")
collision_cli_test(simulate_unstaggered_json 0
  ARGS simulate;--objects;300;--steps;40;--stagger;0;--json
  CHECKS "-DSTDOUT_REGEX=\"horizon_renewals\": 0,.*\"queue_rebuilds\": [2-9][0-9]*,.*\"stagger\": 0.0")
collision_cli_test(error_simulate_stagger 2
  ARGS simulate;--objects;10;--stagger;1.5
  CHECKS "-DSTDERR_REGEX=stagger" -DSTDERR_ONE_LINE=ON)
collision_cli_test(error_simulate_broadphase 2
  ARGS simulate;--objects;10;--broadphase;quadtree
  CHECKS "-DSTDERR_REGEX=broadphase" -DSTDERR_ONE_LINE=ON)
# The demo scene (data/demo/collision.parallax.json): its bodies move, collide, and the queue
# misses nothing that exhaustive checking would find (--verify).
collision_cli_test(simulate_demo_scene 0
  ARGS simulate;--scene;${CMAKE_SOURCE_DIR}/data/demo/collision.parallax.json;--steps;120;--verify;--json
  CHECKS "-DSTDOUT_REGEX=\"collisions\": [1-9][0-9]*,.*\"missed\": 0,.*\"objects\": 23,.*\"scheduling\": \"queue\"")
collision_cli_test(simulate_scene_recompute_text 0
  ARGS simulate;--scene;${CMAKE_SOURCE_DIR}/data/demo/collision.parallax.json;--steps;20;--scheduling;recompute;--restitution;0.5
  CHECKS "-DSTDOUT_REGEX=objects: 23 \\(.*collision.parallax.json\\)\nbroad phase: grid\nscheduling: recompute\n")
collision_cli_test(error_simulate_scene_unknown_body 2
  ARGS simulate;--scene;${collision_out}/unknown-body.parallax.json
  CHECKS "-DKEEP_FILE=${collision_out}/unknown-body.parallax.json"
    "-DKEEP_CONTENT={ \"format\": \"parallax-scene\", \"version\": 1, \"nodes\": [ { \"name\": \"Ball\", \"object\": { \"source\": \"sphere\" } } ], \"extensions\": { \"collision\": { \"bodies\": { \"Bal\": { \"velocity\": [1, 0, 0] } } } } }\n"
    "-DSTDERR_REGEX=unknown-body.parallax.json: extensions/collision/bodies: no visible node with an object is named 'Bal'" -DSTDERR_ONE_LINE=ON)
collision_cli_test(error_simulate_scene_bad_velocity 2
  ARGS simulate;--scene;${collision_out}/bad-velocity.parallax.json
  CHECKS "-DKEEP_FILE=${collision_out}/bad-velocity.parallax.json"
    "-DKEEP_CONTENT={ \"format\": \"parallax-scene\", \"version\": 1, \"nodes\": [ { \"name\": \"Ball\", \"object\": { \"source\": \"sphere\" } } ], \"extensions\": { \"collision\": { \"bodies\": { \"Ball\": { \"velocity\": [1, 0] } } } } }\n"
    "-DSTDERR_REGEX=bad-velocity.parallax.json: extensions/collision/bodies/Ball/velocity: expected three numbers" -DSTDERR_ONE_LINE=ON)
collision_cli_test(error_simulate_nothing 2
  ARGS simulate;--broadphase;sap
  CHECKS "-DSTDERR_REGEX=give --objects N or --scene FILE" -DSTDERR_ONE_LINE=ON)
