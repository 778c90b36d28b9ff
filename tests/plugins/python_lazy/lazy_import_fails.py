# parallax-filter: {"name": "python_never_imported", "label": "Never imported (test)",
#   "help": "Listed from this block; running the script raises on line 10",
#   "properties": [{"name": "level", "type": "integer", "default": 3, "min": 0, "max": 9}]}
# The python_filters plugin lists this filter without running the script (which would fail
# on line 10): `parallax filters` and `parallax plugins` show no problem. Using the filter runs
# the script, and the error names this file and line 10.
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase


raise RuntimeError("this script ran")


class NeverDefined(VTKPythonAlgorithmBase):
    pass
