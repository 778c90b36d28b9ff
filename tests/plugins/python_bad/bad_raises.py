# A script that raises while it is loaded (line 6): reported with path and line.
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase


def explode():
    return 1 / 0


explode()
