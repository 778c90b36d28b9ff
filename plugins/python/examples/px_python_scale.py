# SPDX-License-Identifier: GPL-3.0-or-later
# parallax-filter: {
#   "name": "python_scale", "class": "ScaleFilter",
#   "label": "Scale (Python)",
#   "help": "Scale the points by factor about the centre of their bounds",
#   "properties": [
#     {"name": "factor", "type": "number", "default": 2.0, "min": 0.0,
#      "help": "Scale factor (1 keeps the size)"},
#     {"name": "axes", "type": "choice", "default": "xyz", "choices": ["xyz", "xy", "z"],
#      "help": "Which coordinates to scale"}
#   ]
# }
"""A Parallax filter written in Python: scale a dataset's points about their centre.

Put this file in a folder on the plugin path (--plugin-path DIR, PARALLAX_PLUGIN_PATH or
Tools > Plugins). The python_filters plugin reads the metadata block above without starting
Python, so `parallax filters` and the Filters menu list the filter at no cost; the script runs
the first time the filter is used. Each declared property is set as an attribute of the
instance (``self.factor``) before the filter runs. (A script without the block declares each
filter with a ``parallax_filter`` dict of the same keys on its class, and runs at start-up.)
"""
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonDataModel import vtkPointSet


class ScaleFilter(VTKPythonAlgorithmBase):
    def __init__(self):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=1, inputType="vtkPointSet",
                                        nOutputPorts=1, outputType="vtkPointSet")
        self.factor = 2.0
        self.axes = "xyz"

    def RequestDataObject(self, request, inInfo, outInfo):
        inp = vtkPointSet.GetData(inInfo[0])
        out = vtkPointSet.GetData(outInfo)
        if out is None or not out.IsA(inp.GetClassName()):
            out = inp.NewInstance()
            outInfo.GetInformationObject(0).Set(out.DATA_OBJECT(), out)
        return 1

    def RequestData(self, request, inInfo, outInfo):
        inp = vtkPointSet.GetData(inInfo[0])
        out = vtkPointSet.GetData(outInfo)
        out.DeepCopy(inp)
        b = inp.GetBounds()
        centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
        scaled = {"xyz": (0, 1, 2), "xy": (0, 1), "z": (2,)}[self.axes]
        points = out.GetPoints()
        for i in range(points.GetNumberOfPoints()):
            p = list(points.GetPoint(i))
            for k in scaled:
                p[k] = centre[k] + self.factor * (p[k] - centre[k])
            points.SetPoint(i, p)
        points.Modified()
        return 1
