#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Write the benchmark's generated point cloud: N points (default 10,000,000) spread uniformly
in a sphere of radius 500 (vtkPointSource), with the point array "Elevation" (vtkElevationFilter
along z), as binary VTK XML (.vtp, raw appended data, float32 points).

  make_cloud.py OUT.vtp [N]"""
import sys

# pylint: disable=no-name-in-module
from vtkmodules.vtkFiltersCore import vtkElevationFilter
from vtkmodules.vtkFiltersSources import vtkPointSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


def main(out, n):
    source = vtkPointSource()
    source.SetNumberOfPoints(n)
    source.SetRadius(500.0)
    source.SetDistributionToUniform()
    source.SetOutputPointsPrecision(0)  # single precision, as scanners deliver
    elevation = vtkElevationFilter()
    elevation.SetInputConnection(source.GetOutputPort())
    elevation.SetLowPoint(0, 0, -500)
    elevation.SetHighPoint(0, 0, 500)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(out)
    writer.SetInputConnection(elevation.GetOutputPort())
    writer.SetDataModeToAppended()
    writer.EncodeAppendedDataOff()
    writer.Write()


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 10_000_000)
