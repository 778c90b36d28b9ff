#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python peer of bench_render.sh: Debian's VTK 9.1 Python (vtkmodules) rendering the same
geometry as `parallax render`, with OffScreenRenderingOn on an X window (Debian's VTK has no
OSMesa window, so it needs an X server: bench_render.sh starts an Xvfb).

  px_bench_peer.py demo DATA_DIR --output X.png [--size WxH] [--timing]
  px_bench_peer.py file MESH --output X.png [--size WxH] [--timing]
  px_bench_peer.py noop          (imports the VTK modules and exits: start-up cost)

Only the VTK modules needed are imported (`import vtk` would load all of them)."""
import sys
import time

START = time.perf_counter()

# pylint: disable=wrong-import-position,no-name-in-module
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL object factory)
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkFiltersSources import (vtkArrowSource, vtkCylinderSource,
                                          vtkParametricFunctionSource, vtkPlaneSource,
                                          vtkSphereSource, vtkSuperquadricSource)
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLightKit, vtkPolyDataMapper,
                                         vtkRenderer, vtkRenderWindow,
                                         vtkWindowToImageFilter)


def chain(*steps):
    """world = step[0] * step[1] * ...; a step is (translate, rotate XYZ degrees, scale)."""
    t = vtkTransform()
    for tr, rot, scale in steps:
        t.Translate(*tr)
        t.RotateZ(rot[2])
        t.RotateY(rot[1])
        t.RotateX(rot[0])
        t.Scale(scale, scale, scale)
    return t


def with_normals(source, feature_angle=50.0):
    normals = vtkPolyDataNormals()
    normals.SetInputConnection(source.GetOutputPort())
    normals.SetFeatureAngle(feature_angle)
    normals.Update()
    return normals.GetOutput()


def mesh_normals(poly):
    if poly.GetPointData().GetNormals() or poly.GetNumberOfPolys() == 0:
        return poly
    normals = vtkPolyDataNormals()
    normals.SetInputData(poly)
    normals.SetFeatureAngle(60.0)
    normals.SetSplitting(True)
    normals.ConsistencyOff()
    normals.Update()
    return normals.GetOutput()


def add_actor(renderer, poly, world=None, color=(0.85, 0.85, 0.85), opacity=1.0,
              specular=0.3, specular_power=30.0, edges=False):
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(poly)
    mapper.SetScalarVisibility(False)
    actor = vtkActor()
    actor.SetMapper(mapper)
    if world is not None:
        actor.SetUserMatrix(world.GetMatrix())
    p = actor.GetProperty()
    p.SetColor(*color)
    p.SetOpacity(opacity)
    p.SetSpecular(specular)
    p.SetSpecularPower(specular_power)
    p.SetInterpolationToPhong()
    p.SetEdgeVisibility(edges)
    p.SetEdgeColor(0.1, 0.1, 0.1)
    renderer.AddActor(actor)


def sphere(radius, theta=48, phi=24):
    s = vtkSphereSource()
    s.SetRadius(radius)
    s.SetThetaResolution(theta)
    s.SetPhiResolution(phi)
    return with_normals(s)


def build_demo(renderer, data_dir):
    """data/demo/demo.parallax.json, written out by hand."""
    zero = (0, 0, 0)
    plane = vtkPlaneSource()
    plane.SetOrigin(-3.5, -2.5, 0)
    plane.SetPoint1(3.5, -2.5, 0)
    plane.SetPoint2(-3.5, 2.5, 0)
    plane.SetResolution(14, 10)
    add_actor(renderer, with_normals(plane), chain(((0, -1, 0), (-90, 0, 0), 1.0)),
              color=(0.58, 0.61, 0.66), edges=True, specular=0.05)

    turntable = (zero, (0, 215, 0), 1.0)
    cyl = vtkCylinderSource()
    cyl.SetRadius(0.95)
    cyl.SetHeight(0.25)
    cyl.SetResolution(96)
    add_actor(renderer, with_normals(cyl), chain(turntable, ((0, -0.87, 0), zero, 1.0)),
              color=(0x61 / 255.0, 0x74 / 255.0, 0x8c / 255.0), specular=0.4,
              specular_power=40)
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(data_dir + "/spot.vtp")
    reader.Update()
    if reader.GetOutput().GetNumberOfPoints() == 0:
        raise RuntimeError(data_dir + "/spot.vtp: cannot be read")
    add_actor(renderer, mesh_normals(reader.GetOutput()), chain(turntable),
              color=(0.93, 0.80, 0.66), specular=0.25)

    orrery = ((1.9, 0.25, -1.0), (0, 0, 12), 1.0)
    orbit = (zero, (0, 40, 0), 1.0)
    planet = ((0.9, 0, 0), zero, 1.0)
    add_actor(renderer, sphere(0.32, 64, 32), chain(orrery), color=(1.0, 0.72, 0.22),
              specular=0.6)
    torus = vtkParametricTorus()
    torus.SetRingRadius(0.9)
    torus.SetCrossSectionRadius(0.012)
    ring = vtkParametricFunctionSource()
    ring.SetParametricFunction(torus)
    ring.SetUResolution(64)
    ring.SetVResolution(32)
    ring.SetScalarModeToNone()
    add_actor(renderer, with_normals(ring), chain(orrery, orbit, (zero, (90, 0, 0), 1.0)),
              color=(0.75, 0.78, 0.85), opacity=0.6)
    add_actor(renderer, sphere(0.12), chain(orrery, orbit, planet), color=(0.25, 0.50, 0.95))
    add_actor(renderer, sphere(0.04), chain(orrery, orbit, planet, ((0.22, 0.06, 0), zero, 1.0)),
              color=(0.8, 0.8, 0.8))

    axes = ((-2.2, -0.99, 1.3), zero, 0.7)
    arrow = vtkArrowSource()
    arrow.SetTipLength(0.35)
    arrow.SetTipRadius(0.1)
    arrow.SetShaftRadius(0.03)
    arrow.SetTipResolution(32)
    arrow.SetShaftResolution(32)
    a = with_normals(arrow)
    add_actor(renderer, a, chain(axes), color=(0.90, 0.25, 0.25))
    add_actor(renderer, a, chain(axes, (zero, (0, 0, 90), 1.0)), color=(0.30, 0.80, 0.35))
    add_actor(renderer, a, chain(axes, (zero, (0, -90, 0), 1.0)), color=(0.30, 0.45, 0.95))

    sq = vtkSuperquadricSource()
    sq.SetSize(0.45)
    sq.SetThetaRoundness(0.3)
    sq.SetPhiRoundness(0.3)
    sq.SetToroidal(False)
    sq.SetThetaResolution(48)
    sq.SetPhiResolution(24)
    add_actor(renderer, with_normals(sq), chain(((-1.9, -0.55, -1.0), (0, 30, 0), 1.0)),
              color=(0.62, 0.40, 0.80), specular=0.5)

    renderer.SetBackground(0.08, 0.09, 0.11)
    renderer.SetBackground2(0.36, 0.42, 0.52)
    renderer.GradientBackgroundOn()
    cam = renderer.GetActiveCamera()
    cam.SetPosition(3.3, 2.1, 5.8)
    cam.SetFocalPoint(0.3, -0.2, -0.2)
    cam.SetViewUp(0, 1, 0)
    cam.SetViewAngle(30.0)
    cam.OrthogonalizeViewUp()
    renderer.ResetCameraClippingRange()


def build_file(renderer, path):
    """One data file, default material and view (what `parallax render FILE` shows)."""
    lower = path.lower()
    if lower.endswith(".ply"):
        from vtkmodules.vtkIOPLY import vtkPLYReader as Reader
    elif lower.endswith(".vtp"):
        Reader = vtkXMLPolyDataReader
    elif lower.endswith(".stl"):
        from vtkmodules.vtkIOGeometry import vtkSTLReader as Reader
    elif lower.endswith(".obj"):
        from vtkmodules.vtkIOGeometry import vtkOBJReader as Reader
    else:
        raise RuntimeError(path + ": expected .ply, .vtp, .stl or .obj")
    reader = Reader()
    reader.SetFileName(path)
    reader.Update()
    poly = reader.GetOutput()
    if poly.GetNumberOfPoints() == 0:
        raise RuntimeError(path + ": cannot be read")
    add_actor(renderer, mesh_normals(poly))
    renderer.SetBackground(0.10, 0.11, 0.13)
    renderer.SetBackground2(0.32, 0.36, 0.42)
    renderer.GradientBackgroundOn()
    cam = renderer.GetActiveCamera()
    cam.SetFocalPoint(0, 0, 0)
    cam.SetPosition(0, 0, 1)
    cam.SetViewUp(0, 1, 0)
    cam.Azimuth(30.0)
    cam.Elevation(20.0)
    cam.OrthogonalizeViewUp()
    renderer.ResetCamera()
    renderer.ResetCameraClippingRange()
    cam.OrthogonalizeViewUp()
    renderer.ResetCameraClippingRange()


def main(argv):
    if len(argv) == 2 and argv[1] == "noop":
        return 0  # the imports only: interpreter and VTK module start-up
    if len(argv) < 3 or argv[1] not in ("demo", "file"):
        sys.stderr.write(__doc__)
        return 2
    mode, source = argv[1], argv[2]
    output, width, height, timing = None, 1280, 720, False
    rest = argv[3:]
    i = 0
    while i < len(rest):
        if rest[i] in ("--output", "-o") and i + 1 < len(rest):
            output = rest[i + 1]
            i += 2
        elif rest[i] == "--size" and i + 1 < len(rest):
            width, height = (int(v) for v in rest[i + 1].lower().split("x"))
            i += 2
        elif rest[i] == "--timing":
            timing = True
            i += 1
        else:
            sys.stderr.write(__doc__)
            return 2
    if not output:
        sys.stderr.write(__doc__)
        return 2

    window = vtkRenderWindow()
    window.SetOffScreenRendering(True)
    window.SetMultiSamples(0)
    window.SetSize(width, height)
    renderer = vtkRenderer()
    window.AddRenderer(renderer)
    vtkLightKit().AddLightsToRenderer(renderer)
    if mode == "demo":
        build_demo(renderer, source)
    else:
        build_file(renderer, source)
    frame_start = time.perf_counter()
    window.Render()
    frame_ms = (time.perf_counter() - frame_start) * 1000.0

    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.ShouldRerenderOff()
    writer = vtkPNGWriter()
    writer.SetFileName(output)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    if writer.GetErrorCode() != 0:
        sys.stderr.write("px_bench_peer.py: %s: cannot write the PNG\n" % output)
        return 1
    if timing:
        sys.stderr.write("frame-ms: %.3f\ntotal-ms: %.3f\n"
                         % (frame_ms, (time.perf_counter() - START) * 1000.0))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
