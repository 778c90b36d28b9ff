# A declaration with a property of an unknown type: that class is skipped with the reason;
# the good class of the same file is registered.
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase


class Wrong(VTKPythonAlgorithmBase):
    parallax_filter = {"name": "python_wrong",
                       "properties": [{"name": "colour", "type": "rainbow"}]}


class Identity(VTKPythonAlgorithmBase):
    parallax_filter = {"name": "python_identity", "label": "Identity (Python)"}

    def __init__(self):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=1, inputType="vtkPolyData",
                                        nOutputPorts=1, outputType="vtkPolyData")

    def RequestData(self, request, inInfo, outInfo):
        from vtkmodules.vtkCommonDataModel import vtkPolyData
        vtkPolyData.GetData(outInfo).ShallowCopy(vtkPolyData.GetData(inInfo[0]))
        return 1
