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
    TestFilterRegistry.cxx
  LIBRARIES Parallax::Scene Parallax::IO Parallax::Core VTK::CommonDataModel VTK::IOXML
    VTK::FiltersSources VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling
    VTK::FiltersGeometry VTK::ImagingCore)
parallax_add_gtest(DisplayTests LABEL unit
  SOURCES TestOffAxisProjection.cxx TestDisplayConfiguration.cxx
  LIBRARIES Parallax::Display Parallax::Core)
target_compile_definitions(DisplayTests PRIVATE
  PARALLAX_DISPLAYS_DIR="${CMAKE_SOURCE_DIR}/data/displays")
add_subdirectory(software)

# Tests of the feature modules: tests/unit/<Module>/ is added when Parallax::<Module> is built.
file(GLOB parallax_module_test_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(dir IN LISTS parallax_module_test_dirs)
  get_filename_component(module "${dir}" NAME)
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt" AND TARGET "Parallax::${module}")
    add_subdirectory("${dir}")
  endif()
endforeach()
