# In-tree plugins: built with parallax_add_plugin() exactly as out-of-tree ones are.
add_subdirectory(example)
# Filters written in Python (embedded through VTK's vtkPythonInterpreter).
if(PARALLAX_WRAP_PYTHON)
  add_subdirectory(python)
endif()
