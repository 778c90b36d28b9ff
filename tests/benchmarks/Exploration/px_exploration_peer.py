#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The VTK Python peer of bench_exploration.py: Debian's VTK 9.1 Python doing what
`parallax render` does for the exploration cases, to a PNG, offscreen on an X display
(Debian's VTK has no OSMesa window; the driver starts an Xvfb).

  px_exploration_peer.py mesh FILE.ply OUT.png WxH          read, normals, render
  px_exploration_peer.py cloud FILE.vtp ARRAY OUT.png WxH   points coloured by ARRAY (viridis)
  px_exploration_peer.py volume FILE OUT.png WxH            vtkSmartVolumeMapper, MR ramp

Only the VTK modules needed are imported."""
import sys

# pylint: disable=wrong-import-position,no-name-in-module,unused-import
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL object factory)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401  (the GPU ray caster)
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkFiltersModeling import vtkOutlineFilter
from vtkmodules.vtkIOImage import vtkMetaImageReader, vtkNrrdReader, vtkPNGWriter
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkColorTransferFunction,
                                         vtkPolyDataMapper, vtkRenderer, vtkRenderWindow,
                                         vtkVolume, vtkVolumeProperty, vtkWindowToImageFilter)
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkSmartVolumeMapper


def window(size):
    w, h = (int(v) for v in size.split("x"))
    ren = vtkRenderer()
    ren.SetBackground(0.32, 0.34, 0.43)
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(w, h)
    win.AddRenderer(ren)
    return ren, win


def finish(ren, win, out):
    ren.ResetCamera()
    win.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetFileName(out)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def viridis(lo, hi):
    # The same end points as Parallax's table; the peer's cost does not depend on the colours.
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(256)
    for i in range(256):
        t = i / 255.0
        lut.SetTableValue(i, 0.267 + t * 0.726, 0.005 + t * 0.901, 0.329 - t * 0.185, 1.0)
    lut.SetTableRange(lo, hi)
    return lut


def mesh(path, out, size):
    reader = vtkPLYReader()
    reader.SetFileName(path)
    normals = vtkPolyDataNormals()
    normals.SetInputConnection(reader.GetOutputPort())
    normals.SetFeatureAngle(60.0)
    normals.SetSplitting(True)
    normals.ConsistencyOff()
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(normals.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    ren, win = window(size)
    ren.AddActor(actor)
    finish(ren, win, out)


def cloud(path, array, out, size):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    poly = reader.GetOutput()
    lo, hi = poly.GetPointData().GetArray(array).GetRange()
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(poly)
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray(array)
    mapper.SetLookupTable(viridis(lo, hi))
    mapper.UseLookupTableScalarRangeOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    ren, win = window(size)
    ren.AddActor(actor)
    finish(ren, win, out)


def volume(path, out, size):
    reader = vtkNrrdReader() if path.endswith((".nhdr", ".nrrd")) else vtkMetaImageReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    lo, hi = image.GetPointData().GetScalars().GetRange()
    span = hi - lo
    colour = vtkColorTransferFunction()
    for x, r, g, b in ((0, 0, 0, 0), (0.1, 0.3, 0.18, 0.12), (0.4, 0.78, 0.6, 0.5), (1, 1, 1, 1)):
        colour.AddRGBPoint(lo + x * span, r, g, b)
    opacity = vtkPiecewiseFunction()
    for x, a in ((0, 0), (0.1, 0), (0.4, 0.25), (1, 0.8)):
        opacity.AddPoint(lo + x * span, a)
    prop = vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOn()
    mapper = vtkSmartVolumeMapper()
    mapper.SetInputData(image)
    vol = vtkVolume()
    vol.SetMapper(mapper)
    vol.SetProperty(prop)
    outline = vtkOutlineFilter()
    outline.SetInputData(image)
    frame_mapper = vtkPolyDataMapper()
    frame_mapper.SetInputConnection(outline.GetOutputPort())
    frame = vtkActor()
    frame.SetMapper(frame_mapper)
    ren, win = window(size)
    ren.AddVolume(vol)
    ren.AddActor(frame)
    finish(ren, win, out)


def main(argv):
    kind = argv[1]
    if kind == "mesh":
        mesh(argv[2], argv[3], argv[4])
    elif kind == "cloud":
        cloud(argv[2], argv[3], argv[4], argv[5])
    elif kind == "volume":
        volume(argv[2], argv[3], argv[4])
    else:
        raise SystemExit("unknown case " + kind)


if __name__ == "__main__":
    main(sys.argv)
