# GUI tests of the Rendering extension (Shading dock, depth precision window, the reflection
# coefficients in the Properties panel, the vertex-normals filter), under Xvfb.
target_sources(ParallaxGuiTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/TestRenderingGui.cxx)
parallax_gui_cases(RenderingGui.ClipPlaneCutsTheViewAndUndoes RenderingGui.HighlightTermIsSaved
  RenderingGui.ReflectionCoefficientsInThePropertiesPanel
  RenderingGui.DepthPrecisionWindowShowsFightingAndTheChart
  RenderingGui.VertexNormalsFilterIsInTheRegistry
  RenderingGui.ObjectClipPlaneCutsOnlyThatObject
  RenderingGui.DraggingAPlaneInTheViewIsOneUndoStep
  RenderingGui.ComparisonViewportsUseTheSectionLights)
