# A script with a syntax error on line 4: reported as bad_syntax.py:4, the app keeps running.
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase

class Broken(VTKPythonAlgorithmBase)
    pass
