# Debian packages through CPack (see docs/dev/debian-vtk.md, "Packaging"):
#   parallax          the application (executables, libraries, plugins, data, desktop
#                     integration); dependencies computed by dpkg-shlibdeps
#   parallax-dev      headers, the CMake package and the plugin SDK
#   python3-parallax  the Python package (import parallax)
# Build them with: cpack --config build/CPackConfig.cmake -G DEB -B build/packages
set(CPACK_PACKAGE_NAME "parallax")
set(CPACK_PACKAGE_VENDOR "Parallax developers")
set(CPACK_PACKAGE_CONTACT "Parallax developers <dev@parallax.invalid>")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "VTK-based virtual-reality visualisation workbench")
set(CPACK_RESOURCE_FILE_LICENSE "${CMAKE_CURRENT_SOURCE_DIR}/LICENSE")
set(CPACK_GENERATOR "DEB")
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development python)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME "parallax")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME "parallax-dev")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION "libdevel")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
  "parallax (= ${PROJECT_VERSION}), libvtk9-dev, qtbase5-dev, nlohmann-json3-dev, cmake")
set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME "python3-parallax")
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION "python")
set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "parallax (= ${PROJECT_VERSION}), python3-vtk9")
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "Parallax application: desktop app, command line, plugins")
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION "Parallax headers, CMake package and plugin SDK")
set(CPACK_COMPONENT_PYTHON_DESCRIPTION "Parallax Python package")
include(CPack)
