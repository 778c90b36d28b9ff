# The Python package: `import parallax` in the Python that Debian's VTK is built for
# (/usr/bin/python3 with python3-vtk9). vtk_module_wrap_python wraps the vtkPx classes of the
# modules (plain C++ headers are NOWRAP_HEADERS); __init__.py imports VTK's modules they need
# and every wrapped Parallax module.
include("${VTK_DIR}/vtkModuleWrapPython.cmake")
set(PARALLAX_PYTHON_SITE "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE STRING
  "Python package folder under the prefix (Debian: lib/python3/dist-packages)")
# Modules to wrap (those in this build): a module joins once its public headers are checked
# to wrap cleanly (plain C++ headers must be NOWRAP_HEADERS).
set(parallax_python_candidates Core IO Scene Display Rendering SoftwareRender
  Mocap Kinematics Collision Spatial Modeling Acoustics Exploration)
set(parallax_python_modules)
foreach(name IN LISTS parallax_python_candidates)
  if(TARGET "Parallax::${name}")
    list(APPEND parallax_python_modules "Parallax::${name}")
  endif()
endforeach()
vtk_module_wrap_python(
  MODULES ${parallax_python_modules}
  TARGET Parallax::Python
  WRAPPED_MODULES parallax_python_wrapped
  PYTHON_PACKAGE parallax
  MODULE_DESTINATION "${PARALLAX_PYTHON_SITE}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF
  COMPONENT python)

set(imports "")
foreach(module IN LISTS parallax_python_wrapped)
  get_property(library TARGET "${module}" PROPERTY "INTERFACE_vtk_module_library_name")
  string(APPEND imports "from .${library} import *  # noqa: F401,F403\n")
endforeach()
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/parallax/__init__.py.in" init)
string(REPLACE "@PARALLAX_PYTHON_IMPORTS@" "${imports}" init "${init}")
string(REPLACE "@PARALLAX_VERSION@" "${PROJECT_VERSION}" init "${init}")
file(GENERATE OUTPUT "${CMAKE_BINARY_DIR}/${PARALLAX_PYTHON_SITE}/parallax/__init__.py"
  CONTENT "${init}")
install(FILES "${CMAKE_BINARY_DIR}/${PARALLAX_PYTHON_SITE}/parallax/__init__.py"
  DESTINATION "${PARALLAX_PYTHON_SITE}/parallax" COMPONENT python)
