# Unit tests of Parallax::Spatial (region octrees, the point-cloud octree, BSP trees) and the
# end-to-end tests of `parallax octree` and `parallax bsp`.
parallax_add_gtest(SpatialTests LABEL unit
  SOURCES TestRegionOctree.cxx TestPointOctree.cxx TestBSPTree.cxx TestSpatialRegistry.cxx
  LIBRARIES Parallax::Spatial Parallax::Scene Parallax::IO Parallax::Core VTK::CommonCore VTK::CommonDataModel
    VTK::CommonComputationalGeometry VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersHybrid
    VTK::FiltersSources VTK::IOGeometry
    VTK::IOPLY VTK::IOXML VTK::RenderingCore)

set(spatial_out "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-spatial")
file(MAKE_DIRECTORY "${spatial_out}")
set(spatial_data "${PARALLAX_TEST_DATA_DIR}")
set(spatial_check "${CMAKE_SOURCE_DIR}/tests/cli/RunAndCheck.cmake")

# spatial_cli_test(name RC n ARGS a;b;c [CHECKS -D options])
function(spatial_cli_test name rc)
  cmake_parse_arguments(arg "" "" "ARGS;CHECKS" ${ARGN})
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:parallax>;${arg_ARGS}")
  add_test(NAME cli.spatial.${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECT_RC=${rc} ${arg_CHECKS} -P "${spatial_check}")
  set_tests_properties(cli.spatial.${name} PROPERTIES LABELS cli ENVIRONMENT "DISPLAY=" TIMEOUT 120)
endfunction()

# The hand-worked 8 x 8 quadtree (tests/data/Spatial/quadtree8x8.vti, see its README).
spatial_cli_test(octree_quadtree_json 0
  ARGS octree;${spatial_data}/Spatial/quadtree8x8.vti;--threshold;100;--depth;8;--json
  CHECKS "-DSTDOUT_REGEX=\"black\": 2,.*\"partial\": 0,.*\"white\": 8.*\"inside\": 4.25")
spatial_cli_test(octree_mesh_text 0
  ARGS octree;${spatial_data}/cube1.off;--depth;4
  CHECKS "-DSTDOUT_REGEX=Leaves: +[0-9]+ white, [0-9]+ black, [0-9]+ partial")
spatial_cli_test(octree_writes_htg 0
  ARGS octree;${spatial_data}/42400-IDGH.stl;--depth;5;--output;${spatial_out}/part.htg;--json
  CHECKS "-DSTDOUT_REGEX=\"depth\": 5")
spatial_cli_test(octree_writes_vtu 0
  ARGS octree;${spatial_data}/cube1.off;--depth;3;--output;${spatial_out}/cube.vtu
  CHECKS "-DSTDOUT_REGEX=Wrote .*cube.vtu")
spatial_cli_test(octree_output_readable 0
  ARGS info;--json;${spatial_out}/cube.vtu
  CHECKS "-DSTDOUT_REGEX=\"cells\": [1-9]")
set_tests_properties(cli.spatial.octree_writes_vtu PROPERTIES FIXTURES_SETUP spatial_vtu)
set_tests_properties(cli.spatial.octree_output_readable PROPERTIES FIXTURES_REQUIRED spatial_vtu)
# `parallax info` of a written quadtree shows its real node and leaf counts (13 nodes,
# 10 leaves, 4 levels, worked out by hand in tests/data/Spatial/README.md).
spatial_cli_test(octree_quadtree_htg 0
  ARGS octree;${spatial_data}/Spatial/quadtree8x8.vti;--threshold;100;--depth;8;--output;${spatial_out}/quad.htg
  CHECKS "-DSTDOUT_REGEX=Wrote .*quad.htg")
spatial_cli_test(info_htg_counts 0
  ARGS info;--json;${spatial_out}/quad.htg
  CHECKS "-DSTDOUT_REGEX=\"cells\": 13,.*\"hyper_tree_grid\": {[^}]*\"leaves\": 10,[^}]*\"levels\": 4,[^}]*\"trees\": 1")
set_tests_properties(cli.spatial.octree_quadtree_htg PROPERTIES FIXTURES_SETUP spatial_htg)
set_tests_properties(cli.spatial.info_htg_counts PROPERTIES FIXTURES_REQUIRED spatial_htg)
spatial_cli_test(octree_point_cloud_json 0
  ARGS octree;${spatial_data}/cloud_bin_0.pcd;--json
  CHECKS "-DSTDOUT_REGEX=\"kind\": \"point octree\".*\"points\": 3903")
spatial_cli_test(error_octree_open_surface 2
  ARGS octree;${spatial_data}/color.ply
  CHECKS "-DSTDERR_REGEX=color.ply: the surface is not closed: [0-9]+ boundary edges" -DSTDERR_ONE_LINE=ON)
spatial_cli_test(error_octree_image_needs_threshold 2
  ARGS octree;${spatial_data}/ironProt.vtk
  CHECKS "-DSTDERR_REGEX=ironProt.vtk: an image needs --threshold" -DSTDERR_ONE_LINE=ON)
spatial_cli_test(error_octree_bad_output 2
  ARGS octree;${spatial_data}/cube1.off;--output;${spatial_out}/x.png
  CHECKS "-DSTDERR_REGEX=x.png: the output must be .htg or .vtu" -DSTDERR_ONE_LINE=ON)
spatial_cli_test(error_octree_keeps_old_output 2
  ARGS octree;${spatial_data}/color.ply;--output;${spatial_out}/keep.vtu
  CHECKS "-DKEEP_FILE=${spatial_out}/keep.vtu" "-DKEEP_CONTENT=old" -DSTDERR_ONE_LINE=ON)

spatial_cli_test(bsp_json 0
  ARGS bsp;${spatial_data}/cube1.off;--json
  CHECKS "-DSTDOUT_REGEX=\"nodes\": [1-9][0-9]*.*\"split_polygons\": [0-9]+")
# Convex pieces end in convex cluster leaves, drawn without splits (without power leaves, which
# take whole nodes of this surface before they shrink to cluster size).
spatial_cli_test(bsp_convex_clusters 0
  ARGS bsp;${spatial_data}/cube1.off;--json;--power-below;0
  CHECKS "-DSTDOUT_REGEX=\"cluster_fragments\": [1-9][0-9]*,.*\"clusters\": [1-9]")
# With the default power leaves: most fragments are drawn in power-distance order.
spatial_cli_test(bsp_power_leaves 0
  ARGS bsp;${spatial_data}/cube1.off;--json
  CHECKS "-DSTDOUT_REGEX=\"power_fragments\": [1-9][0-9][0-9][0-9]+,.*\"power_leaves\": [1-9]")
spatial_cli_test(bsp_without_power_weights 0
  ARGS bsp;${spatial_data}/cube1.off;--json;--power-weight-sweeps;0
  CHECKS "-DSTDOUT_REGEX=\"power_weight_seconds\": 0[,.]")
spatial_cli_test(error_bsp_bad_power_weight_sweeps 2
  ARGS bsp;${spatial_data}/cube1.off;--power-weight-sweeps;-3
  CHECKS "-DSTDERR_REGEX=--power-weight-sweeps" -DSTDERR_ONE_LINE=ON)
spatial_cli_test(error_bsp_bad_power_below 2
  ARGS bsp;${spatial_data}/cube1.off;--power-below;-1
  CHECKS "-DSTDERR_REGEX=--power-below" -DSTDERR_ONE_LINE=ON)
spatial_cli_test(bsp_writes_sorted 0
  ARGS bsp;${spatial_data}/owl_decimated.vtp;--eye;0,0,5;--output;${spatial_out}/owl-sorted.vtp
  CHECKS "-DSTDOUT_REGEX=Fragments: +[0-9]+")
spatial_cli_test(bsp_output_readable 0
  ARGS info;--json;${spatial_out}/owl-sorted.vtp
  CHECKS "-DSTDOUT_REGEX=\"polys\": [1-9]")
set_tests_properties(cli.spatial.bsp_writes_sorted PROPERTIES FIXTURES_SETUP spatial_bsp)
set_tests_properties(cli.spatial.bsp_output_readable PROPERTIES FIXTURES_REQUIRED spatial_bsp)
spatial_cli_test(error_bsp_output_needs_eye 2
  ARGS bsp;${spatial_data}/cube1.off;--output;${spatial_out}/y.vtp
  CHECKS "-DSTDERR_REGEX=--output: needs --eye" -DSTDERR_ONE_LINE=ON)
spatial_cli_test(error_bsp_bad_eye 2
  ARGS bsp;${spatial_data}/cube1.off;--eye;1,2
  CHECKS "-DSTDERR_REGEX=--eye: expected x,y,z" -DSTDERR_ONE_LINE=ON)
spatial_cli_test(error_bsp_point_cloud 2
  ARGS bsp;${spatial_data}/cloud_bin_0.pcd
  CHECKS "-DSTDERR_REGEX=cloud_bin_0.pcd: .*no polygons" -DSTDERR_ONE_LINE=ON)

# Offscreen (OSMesa) image comparison: BSP order against depth peeling and centroid sorting.
parallax_add_gtest(SpatialRenderTests LABEL render OFFSCREEN
  SOURCES TestBSPTranslucency.cxx
  LIBRARIES Parallax::Spatial VTK::CommonCore VTK::CommonDataModel VTK::FiltersHybrid
    VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2)

# The filters in the registry: `parallax filters` lists them, `parallax apply` runs them.
spatial_cli_test(filters_listed 0 ARGS filters
  CHECKS "-DSTDOUT_REGEX=octree.*point_lod.*bsp_sort|bsp_sort.*octree.*point_lod")
spatial_cli_test(apply_octree_leaves 0
  ARGS apply;${spatial_data}/cube1.off;-f;octree;--set;depth=3;-o;${spatial_out}/apply-octree.vtu;--json
  CHECKS "-DSTDOUT_REGEX=\"cells\": [1-9]")
spatial_cli_test(apply_octree_cloud 0
  ARGS apply;${spatial_data}/cloud_bin_0.pcd;-f;octree;--set;depth=4;-o;${spatial_out}/apply-cloud.vtu;--json
  CHECKS "-DSTDOUT_REGEX=\"cells\": [1-9]")
spatial_cli_test(apply_bsp_sort 0
  ARGS apply;${spatial_data}/cube1.off;-f;bsp_sort;--set;eye=1,2,3;-o;${spatial_out}/apply-sorted.vtp;--json
  CHECKS "-DSTDOUT_REGEX=\"cells\": [1-9][0-9][0-9][0-9][0-9]")
# The parameter power_below (0: no power leaves; the tree then splits more: 32,558 output
# triangles instead of 18,598).
spatial_cli_test(apply_bsp_sort_without_power_leaves 0
  ARGS apply;${spatial_data}/cube1.off;-f;bsp_sort;--set;eye=1,2,3;--set;power_below=0;-o;${spatial_out}/apply-sorted-plain.vtp;--json
  CHECKS "-DSTDOUT_REGEX=\"cells\": [1-9][0-9][0-9][0-9][0-9]")
spatial_cli_test(apply_point_lod 0
  ARGS apply;${spatial_data}/cloud_bin_0.pcd;-f;point_lod;--set;pixels=8;-o;${spatial_out}/apply-lod.vtp;--json
  CHECKS "-DSTDOUT_REGEX=\"points\": [1-9]")
spatial_cli_test(error_apply_octree_depth 2
  ARGS apply;${spatial_data}/cube1.off;-f;octree;--set;depth=40;-o;${spatial_out}/x.vtu
  CHECKS "-DSTDERR_REGEX=depth" -DSTDERR_ONE_LINE=ON)
spatial_cli_test(apply_octree_tree 0
  ARGS apply;${spatial_data}/cube1.off;-f;octree;--set;depth=3;--set;output=tree;-o;${spatial_out}/apply-octree.htg;--json
  CHECKS "-DSTDOUT_REGEX=\"data_type\": \"vtkHyperTreeGrid\""
    "-DEXPECT_FILE=${spatial_out}/apply-octree.htg" "-DEXPECT_FILE_PREFIX=<?xml")

# The Spatial and Modeling registry filters from Debian's python3 (import parallax,
# vtkPxRegistryFilter), checked against analytic values; label python like tests/python.
if(PARALLAX_WRAP_PYTHON AND TARGET Parallax::Modeling)
  add_test(NAME python.geometry_filters
    COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/test_geometry_python.py")
  set_tests_properties(python.geometry_filters PROPERTIES LABELS python TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PARALLAX_PYTHON_SITE};DISPLAY=")
endif()
