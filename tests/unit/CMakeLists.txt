parallax_add_gtest(CoreTests LABEL unit
  SOURCES TestTransform.cxx TestUnitsAndErrors.cxx TestAtomicFile.cxx
  LIBRARIES Parallax::Core VTK::CommonCore VTK::CommonMath VTK::CommonExecutionModel
    VTK::FiltersSources)
parallax_add_gtest(IOTests LABEL unit
  SOURCES TestReaderRegistry.cxx
  LIBRARIES Parallax::IO Parallax::Core VTK::CommonDataModel VTK::IOXML VTK::FiltersSources
    VTK::FiltersCore
    VTK::ImagingCore VTK::ImagingSources)
parallax_add_gtest(SceneTests LABEL unit
  SOURCES TestScene.cxx TestSceneFile.cxx TestSceneDocument.cxx TestProceduralSources.cxx
  LIBRARIES Parallax::Scene Parallax::IO Parallax::Core VTK::CommonDataModel VTK::IOXML
    VTK::FiltersSources VTK::FiltersCore)
parallax_add_gtest(DisplayTests LABEL unit
  SOURCES TestOffAxisProjection.cxx TestDisplayConfiguration.cxx
  LIBRARIES Parallax::Display Parallax::Core)
target_compile_definitions(DisplayTests PRIVATE
  PARALLAX_DISPLAYS_DIR="${CMAKE_SOURCE_DIR}/data/displays")
add_subdirectory(software)
