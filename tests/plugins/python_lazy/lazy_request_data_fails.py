# parallax-filter: {"name": "python_fails_in_request_data", "class": "Failing",
#   "help": "RequestData raises ZeroDivisionError (in ratio, line 9)"}
# An exception inside RequestData: the filter's error names this file and line 9 (the
# innermost frame in this script), not VTK's "Failure when calling method" text.
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase


def ratio(a, b):
    return a / b


class Failing(VTKPythonAlgorithmBase):
    def __init__(self):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=1, inputType="vtkPolyData",
                                        nOutputPorts=1, outputType="vtkPolyData")

    def RequestData(self, request, inInfo, outInfo):
        from vtkmodules.vtkCommonDataModel import vtkPolyData
        vtkPolyData.GetData(outInfo).ShallowCopy(vtkPolyData.GetData(inInfo[0]))
        return ratio(1, 0)
