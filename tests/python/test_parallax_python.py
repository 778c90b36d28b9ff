#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python package in Debian's python3: readers and registry filters in a VTK pipeline,
checked against VTK used directly; errors name the file."""
import sys

import parallax
from vtkmodules.vtkCommonDataModel import vtkPlane
from vtkmodules.vtkFiltersGeneral import vtkTableBasedClipDataSet

data = sys.argv[1]
failures = []

reader = parallax.vtkPxFileReader()
reader.SetFileName(f"{data}/cube1.off")
reader.Update()
mesh = reader.GetOutput()
if reader.GetFormatName() != "OpenMesh (OFF, OM)" or mesh.GetNumberOfPoints() == 0:
    failures.append(f"reader: {reader.GetFormatName()!r}, {mesh.GetNumberOfPoints()} points")

clip = parallax.vtkPxRegistryFilter()
clip.SetFilterName("clip")
clip.SetParameter("normal", 0.0, 0.0, 1.0)
clip.SetInputConnection(reader.GetOutputPort())
clip.Update()
plane = vtkPlane()
plane.SetNormal(0, 0, 1)
direct = vtkTableBasedClipDataSet()
direct.SetClipFunction(plane)
direct.SetInputData(mesh)
direct.Update()
ours, theirs = clip.GetOutput(), direct.GetOutput()
if ours.GetClassName() != theirs.GetClassName() or \
        ours.GetNumberOfCells() != theirs.GetNumberOfCells() or ours.GetNumberOfCells() == 0:
    failures.append(f"clip: {ours.GetClassName()} {ours.GetNumberOfCells()} vs "
                    f"{theirs.GetClassName()} {theirs.GetNumberOfCells()}")

# JSON parameters and validation against the declaration.
clip.SetParametersJSON('{"normal": [0, 0], "invert": true}')
if "takes 3 numbers" not in clip.Validate():
    failures.append(f"validation: {clip.Validate()!r}")

# A bad file: an error naming it, an empty output, no crash.
bad = parallax.vtkPxFileReader()
bad.SetFileName(f"{data}/does-not-exist.ply")
bad.GlobalWarningDisplayOff()
bad.Update()
if "does-not-exist.ply" not in bad.GetLastError():
    failures.append(f"bad file: {bad.GetLastError()!r}")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("parallax", parallax.__version__, "works in", sys.executable)
