# GUI tests of the Collision dock (Tools > Detect collisions), under Xvfb.
target_sources(ParallaxGuiTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/TestCollisionGui.cxx)
parallax_gui_cases(CollisionGui.OverlappingSpheresAreHighlighted CollisionGui.TimeCriticalDemoRuns
  CollisionGui.MovingIntoContactIsTakenBack CollisionGui.MouseDragStopsAtTheExactContact
  CollisionGui.DemoSceneFileRuns CollisionGui.RightDragTurnsAndStopsAtContact)
