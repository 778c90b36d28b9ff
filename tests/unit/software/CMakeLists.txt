parallax_add_gtest(SoftwareRenderTests LABEL unit
  SOURCES
    TestSeedTransform.cxx
    TestBackfaceCuller.cxx
    TestPolygonClipper.cxx
    TestScanConverter.cxx
    TestBresenhamLine.cxx
    TestDepthBuffer.cxx
    TestShading.cxx
    TestSoftwareRenderer.cxx
    TestClipPlanes.cxx
    TestShadingSettings.cxx
    TestVertexNormals.cxx
    TestMeshTopology.cxx
    TestParallelStages.cxx
  LIBRARIES Parallax::SoftwareRender Parallax::Display Parallax::Scene Parallax::Core
    VTK::CommonCore VTK::CommonDataModel VTK::CommonTransforms VTK::RenderingCore
    VTK::FiltersCore VTK::FiltersSources)

# Not a test: renders a scene, prints median timings, compares with a reference PNG
# (modules/SoftwareRender/README.md shows how the numbers there were made).
add_executable(px-software-render pxSoftwareRenderTool.cxx)
target_link_libraries(px-software-render PRIVATE Parallax::SoftwareRender Parallax::Scene
  Parallax::Core VTK::CommonCore VTK::CommonDataModel VTK::IOImage)

# CLI end to end: the software pipeline's filters in `parallax apply` and `parallax filters`.
set(software_cli_out "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-software")
file(MAKE_DIRECTORY "${software_cli_out}")
function(software_cli_test name rc)
  cmake_parse_arguments(arg "" "" "ARGS;CHECKS" ${ARGN})
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:parallax>;${arg_ARGS}")
  add_test(NAME cli.software.${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECT_RC=${rc} ${arg_CHECKS}
      -P "${CMAKE_SOURCE_DIR}/tests/cli/RunAndCheck.cmake")
  set_tests_properties(cli.software.${name} PROPERTIES LABELS cli ENVIRONMENT "DISPLAY="
    TIMEOUT 120)
endfunction()
software_cli_test(vertex_normals_listed 0 ARGS filters
  CHECKS "-DSTDOUT_REGEX=vertex-normals")
software_cli_test(vertex_normals_apply 0
  ARGS apply;${PARALLAX_TEST_DATA_DIR}/cube1.off;--filter;vertex-normals;--set;weighting=area;--set;feature_angle=30;-o;${software_cli_out}/normals.vtp;--json
  CHECKS "-DSTDOUT_REGEX=\"points\": [0-9][0-9][0-9][0-9]+" "-DEXPECT_FILE=${software_cli_out}/normals.vtp"
    "-DEXPECT_FILE_MIN_SIZE=200")
software_cli_test(vertex_normals_bad_weighting 2
  ARGS apply;${PARALLAX_TEST_DATA_DIR}/cube1.off;--filter;vertex-normals;--set;weighting=cubic;-o;${software_cli_out}/bad.vtp
  CHECKS "-DSTDERR_REGEX=parallax: error: .*weighting" "-DNO_OUTPUT_FILE=${software_cli_out}/bad.vtp")
