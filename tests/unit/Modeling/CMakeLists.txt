parallax_add_gtest(ModelingTests LABEL unit
  SOURCES TestMeshBoolean.cxx TestMeshBooleanPaths.cxx TestSplineSurface.cxx TestImplicitShape.cxx
    TestModelingRegistry.cxx
  LIBRARIES Parallax::Modeling Parallax::Scene Parallax::IO Parallax::Core VTK::CommonDataModel
    VTK::FiltersGeometry
    VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources)

# End-to-end tests of `parallax csg`, `parallax spline` and `parallax implicit`.
set(modeling_out "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-modeling")
file(MAKE_DIRECTORY "${modeling_out}")
set(modeling_data "${PARALLAX_TEST_DATA_DIR}/Modeling")
set(modeling_check "${CMAKE_SOURCE_DIR}/tests/cli/RunAndCheck.cmake")

# modeling_cli_test(name rc ARGS a;b;c [CHECKS -D...] [SETUP fixture] [REQUIRES fixture])
function(modeling_cli_test name rc)
  cmake_parse_arguments(arg "" "SETUP;REQUIRES" "ARGS;CHECKS" ${ARGN})
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:parallax>;${arg_ARGS}")
  add_test(NAME cli.modeling.${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECT_RC=${rc} ${arg_CHECKS}
      -P "${modeling_check}")
  set_tests_properties(cli.modeling.${name} PROPERTIES LABELS cli ENVIRONMENT "DISPLAY="
    TIMEOUT 120)
  if(arg_SETUP)
    set_tests_properties(cli.modeling.${name} PROPERTIES FIXTURES_SETUP ${arg_SETUP})
  endif()
  if(arg_REQUIRES)
    set_tests_properties(cli.modeling.${name} PROPERTIES FIXTURES_REQUIRED ${arg_REQUIRES})
  endif()
endfunction()

# Offset unit cubes: union 2 - 1/8, intersection 1/8, difference 7/8 (analytic).
modeling_cli_test(csg_union_json 0
  ARGS csg;${modeling_data}/cube_a.off;${modeling_data}/cube_b.off;--op;union;--output;${modeling_out}/union.vtp;--json
  CHECKS "-DSTDOUT_REGEX=\"closed\": true.*\"triangles\": [0-9]+.*\"volume\": 1\\.87(5|49999)"
  SETUP modeling_union)
modeling_cli_test(csg_intersection_text 0
  ARGS csg;${modeling_data}/cube_a.off;${modeling_data}/cube_b.off;--op;intersection;-o;${modeling_out}/inter.stl
  CHECKS "-DSTDOUT_REGEX=^intersection: [0-9]+ triangles, volume 0\\.125, closed")
modeling_cli_test(csg_difference_fast 0
  ARGS csg;${modeling_data}/cube_a.off;${modeling_data}/cube_b.off;--op;difference;--fast;--check-result;--json
  CHECKS "-DSTDOUT_REGEX=\"kernel\": \"epick\".*\"self_intersecting\": false.*\"volume\": 0\\.875")
modeling_cli_test(csg_result_readable 0 ARGS info;${modeling_out}/union.vtp
  CHECKS "-DSTDOUT_REGEX=Points" REQUIRES modeling_union)
modeling_cli_test(csg_tree 0 ARGS csg;--tree;${modeling_data}/tree.json;--json
  CHECKS "-DSTDOUT_REGEX=\"closed\": true.*\"leaves\": 3.*\"operations\": 2")
modeling_cli_test(error_csg_open_input 2
  ARGS csg;${PARALLAX_TEST_DATA_DIR}/color.ply;${modeling_data}/cube_a.off;-o;${modeling_out}/x.vtp
  CHECKS "-DSTDERR_REGEX=color.ply: mesh is not closed: [0-9]+ boundary edges" -DSTDERR_ONE_LINE=ON)
modeling_cli_test(error_csg_one_input 2 ARGS csg;${modeling_data}/cube_a.off;--json
  CHECKS "-DSTDERR_REGEX=give two meshes" -DSTDERR_ONE_LINE=ON)
modeling_cli_test(error_csg_output_type 2
  ARGS csg;${modeling_data}/cube_a.off;${modeling_data}/cube_b.off;-o;${modeling_out}/x.png
  CHECKS "-DSTDERR_REGEX=x.png: unsupported output type '.png'" -DSTDERR_ONE_LINE=ON)
modeling_cli_test(error_csg_bad_tree 2 ARGS csg;--tree;${modeling_out}/bad-tree.json;--json
  CHECKS "-DKEEP_FILE=${modeling_out}/bad-tree.json"
    "-DKEEP_CONTENT={\"op\": \"union\", \"children\": [{\"primitive\": \"box\"}]}"
    "-DSTDERR_REGEX=bad-tree.json: at /children: an operation needs exactly two children"
    -DSTDERR_ONE_LINE=ON)

modeling_cli_test(spline_teapot 0
  ARGS spline;--teapot;--resolution;4;--output;${modeling_out}/teapot.vtp;--json
  CHECKS "-DSTDOUT_REGEX=\"patches\": 32.*\"triangles\": 1024" SETUP modeling_teapot)
modeling_cli_test(spline_teapot_readable 0 ARGS info;${modeling_out}/teapot.vtp
  CHECKS "-DSTDOUT_REGEX=Points: +800" REQUIRES modeling_teapot)
modeling_cli_test(spline_bpt_file 0 ARGS spline;${modeling_data}/teapot.bpt;-r;2;--json
  CHECKS "-DSTDOUT_REGEX=\"patches\": 32.*\"triangles\": 256")
modeling_cli_test(error_spline_missing 2 ARGS spline;/no/such/net.bpt;--json
  CHECKS "-DSTDERR_REGEX=/no/such/net.bpt: cannot open the file" -DSTDERR_ONE_LINE=ON)

modeling_cli_test(implicit_inline_sphere 0
  ARGS "implicit;{\"primitive\": \"sphere\", \"radius\": 1};--resolution;48;-o;${modeling_out}/ball.ply;--json"
  CHECKS "-DSTDOUT_REGEX=\"closed\": true.*\"volume\": 4\\.1[0-9]*")
modeling_cli_test(error_implicit_bad_shape 2
  ARGS "implicit;{\"op\": \"smooth_union\", \"children\": []};--json"
  CHECKS "-DSTDERR_REGEX=shape: at /children: an operation needs exactly two children"
    -DSTDERR_ONE_LINE=ON)

# Offscreen (OSMesa) render of a scene's "csg" object against the separately computed mesh.
parallax_add_gtest(ModelingRenderTests LABEL render OFFSCREEN
  SOURCES TestCsgRender.cxx ${CMAKE_SOURCE_DIR}/tests/render/pxImageComparison.cxx
  LIBRARIES Parallax::Modeling Parallax::Scene Parallax::IO Parallax::Core VTK::ImagingCore
    VTK::IOImage VTK::RenderingOpenGL2)
target_include_directories(ModelingRenderTests PRIVATE ${CMAKE_SOURCE_DIR}/tests/render)

# The filters, sources and "csg" objects in the shared registries (apply, filters, render).
modeling_cli_test(apply_boolean_box 0
  ARGS apply;${modeling_data}/cube_a.off;-f;boolean;--set;operand=box;--set;center=1,1,1;--set;operation=difference;-o;${modeling_out}/apply-diff.vtp;--json
  CHECKS "-DSTDOUT_REGEX=\"cells\": [1-9]")
modeling_cli_test(error_apply_boolean_open 2
  ARGS apply;${PARALLAX_TEST_DATA_DIR}/color.ply;-f;boolean;-o;${modeling_out}/x.vtp
  CHECKS "-DSTDERR_REGEX=not closed" -DSTDERR_ONE_LINE=ON)
modeling_cli_test(render_csg_scene 0
  ARGS render;${modeling_data}/csg.parallax.json;-o;${modeling_out}/csg-scene.png;-s;320x240
  CHECKS "-DEXPECT_FILE=${modeling_out}/csg-scene.png")
modeling_cli_test(error_csg_scene_bad_tree 2
  ARGS render;${modeling_out}/bad-csg.parallax.json;-o;${modeling_out}/bad.png
  CHECKS "-DKEEP_FILE=${modeling_out}/bad-csg.parallax.json"
    "-DKEEP_CONTENT={\"format\": \"parallax-scene\", \"version\": 1, \"nodes\": [{\"name\": \"x\", \"object\": {\"csg\": {\"op\": \"xor\", \"children\": []}}}]}"
    "-DSTDERR_REGEX=bad-csg.parallax.json: at /nodes/0/object/csg.*op" -DSTDERR_ONE_LINE=ON)
