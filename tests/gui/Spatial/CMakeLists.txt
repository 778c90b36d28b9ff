# GUI tests of the Spatial dock (Tools > Octree of selected object), under Xvfb.
target_sources(ParallaxGuiTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/TestSpatialGui.cxx)
parallax_gui_cases(SpatialGui.OctreeOfSelectedSphere SpatialGui.OctreeNeedsAClosedSelection
  SpatialGui.OctreeOfPointCloudAndOfImage SpatialGui.LevelOfDetailFollowsTheCamera
  SpatialGui.BspPlanesAndTranslucentDrawing)
