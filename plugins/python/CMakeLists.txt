# python_filters: filters written in Python (*.py on the plugin search path), embedded through
# VTK's vtkPythonInterpreter. Built where Debian's VTK has its Python parts.
find_package(Python3 3.9 COMPONENTS Development.Embed)
find_package(VTK COMPONENTS PythonInterpreter WrappingPythonCore Python FiltersPython)
if(NOT Python3_Development.Embed_FOUND OR NOT TARGET VTK::PythonInterpreter OR
   NOT TARGET VTK::WrappingPythonCore)
  message(STATUS "python_filters plugin: skipped (no embeddable Python or VTK::PythonInterpreter)")
  return()
endif()
parallax_add_plugin(NAME python_filters
  VERSION 1.0.0
  DESCRIPTION "Filters written in Python (VTKPythonAlgorithmBase with a parallax_filter declaration), from *.py files on the plugin path"
  COMPONENT python
  SOURCES pxPythonFiltersPlugin.cxx
  MODULES Parallax::Scene VTK::CommonCore VTK::CommonExecutionModel VTK::PythonInterpreter
    VTK::WrappingPythonCore Python3::Python Qt5::Core ${CMAKE_DL_LIBS})
# The example script is not in the default plugin folder (every start would pay for Python):
# add share/parallax/python-filters to the plugin path to use it.
# In the python3-parallax package (component python) with the plugin: the application package
# does not depend on libpython.
install(FILES examples/px_python_scale.py
  DESTINATION "${CMAKE_INSTALL_DATADIR}/parallax/python-filters" COMPONENT python)
