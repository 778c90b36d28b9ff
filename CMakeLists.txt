# Parallax: a VTK-based virtual-reality visualisation workbench.
# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)

# C is enabled on purpose: Debian's VTK config links VTK::mpi to MPI::MPI_C, and PCL's config
# looks VTK up again; with a C++-only project FindMPI fails inside VTK-targets.cmake.
project(Parallax VERSION 0.1.0 DESCRIPTION "VTK-based VR visualisation workbench"
  HOMEPAGE_URL "https://example.invalid/parallax" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(BUILD_SHARED_LIBS ON CACHE BOOL "Build shared libraries (VTK modules build static otherwise)")
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(PARALLAX_WERROR "Treat warnings in Parallax code as errors" OFF)
option(PARALLAX_BUILD_GUI "Build the Qt desktop shell" ON)
option(PARALLAX_BUILD_TESTING "Build the tests" ON)
option(PARALLAX_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(PARALLAX_WRAP_PYTHON "Build the Python package (import parallax)" ON)

# Before any add_test() (in-tree plugins register theirs before tests/ is added).
if(PARALLAX_BUILD_TESTING)
  enable_testing()
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs) # must come before vtk_module_build
include(ParallaxCompilerSettings)

# Executables land in build/bin (README and scripts rely on it), libraries in
# build/<libdir>: the build tree has the installed layout, so both use the same relative
# RUNPATH. (CMake 3.25's own build RPATH ends in an empty entry, which makes the loader search
# the current directory: a planted library there would be loaded.)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_BUILD_WITH_INSTALL_RPATH ON)

set(PARALLAX_VTK_COMPONENTS
  CommonColor CommonComputationalGeometry CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
  FiltersCore FiltersGeneral FiltersGeometry FiltersModeling FiltersSources
  IOGeometry IOImage IOLegacy IOPLY IOXML ImagingCore
  InteractionStyle RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2
  GUISupportQt)
find_package(VTK 9.1 REQUIRED COMPONENTS ${PARALLAX_VTK_COMPONENTS})
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED CONFIG)
# CGAL puts its own FindOpenMesh.cmake on the module path: ask for the config file explicitly.
find_package(OpenMesh REQUIRED CONFIG)
find_package(PCL 1.12 REQUIRED COMPONENTS common io)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

set(PARALLAX_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# The Qt-free library layer: VTK modules under modules/.
file(GLOB parallax_module_files "${CMAKE_CURRENT_SOURCE_DIR}/modules/*/vtk.module")
# Modules to leave out of this build (folder names), e.g. one still being written.
set(PARALLAX_SKIP_MODULES "" CACHE STRING "Module folders under modules/ not to build")
foreach(skip IN LISTS PARALLAX_SKIP_MODULES)
  list(REMOVE_ITEM parallax_module_files "${CMAKE_CURRENT_SOURCE_DIR}/modules/${skip}/vtk.module")
endforeach()
vtk_module_scan(
  MODULE_FILES ${parallax_module_files}
  WANT_BY_DEFAULT ON
  HIDE_MODULES_FROM_CACHE ON
  PROVIDES_MODULES parallax_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${parallax_modules}
  INSTALL_EXPORT ParallaxModules
  PACKAGE Parallax
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/parallax"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/parallax"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/parallax"
  HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/parallax"
  VERSION "${PROJECT_VERSION}"
  SOVERSION 1)

if(PARALLAX_WRAP_PYTHON)
  # The Python Debian's VTK is built for (python3-vtk9), not another python3 on PATH.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  add_subdirectory(python)
endif()

# OSMesa glue for headless executables (not a VTK module: see modules/Offscreen/README.md).
add_subdirectory(modules/Offscreen)
# Plugins (app/pluginapi, app/pluginhost; docs/plugins/): the host is on Qt Core only, so the
# CLI loads plugins too. In-tree plugins build into the build tree's plugin folder, where the
# executables look by default (<bin>/../lib/parallax/plugins), as they do when installed.
find_package(Qt5 5.15 REQUIRED COMPONENTS Core)
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/app/pluginapi/pxPluginApi.h" api_line
  REGEX "^#define PARALLAX_PLUGIN_API_VERSION [0-9]+$")
string(REGEX REPLACE ".* " "" PARALLAX_PLUGIN_API_VERSION "${api_line}")
set(PARALLAX_PLUGIN_BUILD_DIR "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/parallax/plugins")
include(ParallaxPlugin)
add_subdirectory(app/pluginhost)
add_subdirectory(tools/cli)
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/plugins/CMakeLists.txt")
  add_subdirectory(plugins)
endif()

# The SDK: find_package(Parallax REQUIRED COMPONENTS PluginSDK) against an installed tree.
include(CMakePackageConfigHelpers)
list(JOIN PARALLAX_VTK_COMPONENTS " " PARALLAX_SDK_VTK_COMPONENTS)
configure_package_config_file(cmake/ParallaxConfig.cmake.in
  "${CMAKE_BINARY_DIR}/ParallaxConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/parallax")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/ParallaxConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/ParallaxConfig.cmake"
  "${CMAKE_BINARY_DIR}/ParallaxConfigVersion.cmake" cmake/ParallaxPlugin.cmake
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/parallax" COMPONENT development)
set_target_properties(ParallaxPluginAPI PROPERTIES EXPORT_NAME PluginAPI)
install(TARGETS ParallaxPluginAPI EXPORT ParallaxPluginSDK COMPONENT development)
install(EXPORT ParallaxPluginSDK NAMESPACE Parallax:: FILE ParallaxPluginSDK-targets.cmake
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/parallax" COMPONENT development)
if(PARALLAX_BUILD_GUI AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt")
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets OpenGL Test)
  add_subdirectory(app)
endif()

if(PARALLAX_BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

install(DIRECTORY data/demo DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/parallax" COMPONENT runtime)
install(FILES data/README.md LICENSE DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/parallax"
  COMPONENT runtime)
include(packaging/CPackConfig.cmake)
if(PARALLAX_BUILD_GUI)
  install(FILES packaging/parallax.desktop
    DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/applications" COMPONENT runtime)
  install(FILES packaging/org.parallax.Parallax.metainfo.xml
    DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/metainfo" COMPONENT runtime)
  install(FILES packaging/icons/parallax.svg
    DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/icons/hicolor/scalable/apps" COMPONENT runtime)
endif()
install(FILES packaging/parallax-mime.xml DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/mime/packages"
  RENAME parallax.xml COMPONENT runtime)
install(DIRECTORY docs/ DESTINATION "${CMAKE_INSTALL_DOCDIR}" COMPONENT runtime)
