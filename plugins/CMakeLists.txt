# In-tree plugins: built with parallax_add_plugin() exactly as out-of-tree ones are.
add_subdirectory(example)
