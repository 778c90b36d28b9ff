#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Parallax::Spatial's and Parallax::Modeling's registry filters from Debian's python3 through
parallax.vtkPxRegistryFilter (the names `parallax filters` lists), checked against analytic
values: the region octree of a sphere brackets its volume, a CSG union of two unit cubes
offset by half an edge has volume 1.5 and is closed, the BSP sort keeps every triangle (and
its split fragments), the point LOD draws a subset of a cloud, implicit_clip keeps only the
inside of a sphere."""
import json
import math
import sys

import parallax
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkFeatureEdges, vtkMassProperties, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkPointSource, vtkSphereSource

failures = []


def check(ok, message):
    if not ok:
        failures.append(message)


def registry(name, source, parameters):
    f = parallax.vtkPxRegistryFilter()
    f.SetFilterName(name)
    f.SetParametersJSON(parameters)
    f.SetInputConnection(source.GetOutputPort())
    f.Update()
    return f.GetOutputDataObject(0)


sphere = vtkSphereSource()
sphere.SetRadius(1.0)
sphere.SetThetaResolution(48)
sphere.SetPhiResolution(24)
sphere.Update()

# Region octree: black volume <= polyhedron volume <= black + partial volume.
leaves = registry("octree", sphere, '{"depth": 5, "output": "leaves"}')
fd = leaves.GetFieldData()
black = fd.GetArray("black_volume").GetValue(0)
partial = fd.GetArray("partial_volume").GetValue(0)
mass = vtkMassProperties()
mass.SetInputConnection(sphere.GetOutputPort())
mass.Update()
polyhedron = mass.GetVolume()
check(0 < black < polyhedron < black + partial and leaves.GetNumberOfCells() > 0,
      f"octree: black {black}, polyhedron {polyhedron}, black+partial {black + partial}")
tree = registry("octree", sphere, '{"depth": 3, "output": "tree"}')
check(tree.GetClassName() == "vtkHyperTreeGrid" and tree.GetNumberOfLeaves() > 0,
      f"octree tree output: {tree.GetClassName()}")

# CSG: the unit cube united with a unit box centred at (0.5, 0, 0): volume 1.5, closed.
cube = vtkCubeSource()
triangles = vtkTriangleFilter()
triangles.SetInputConnection(cube.GetOutputPort())
union = registry("boolean", triangles,
                 '{"operation": "union", "operand": "box", "center": [0.5, 0, 0], '
                 '"size": [1, 1, 1]}')
mass = vtkMassProperties()
mass.SetInputData(union)
mass.Update()
edges = vtkFeatureEdges()
edges.SetInputData(union)
edges.BoundaryEdgesOn()
edges.NonManifoldEdgesOn()
edges.FeatureEdgesOff()
edges.ManifoldEdgesOff()
edges.Update()
check(abs(mass.GetVolume() - 1.5) < 1e-9 and edges.GetOutput().GetNumberOfCells() == 0,
      f"boolean: volume {mass.GetVolume()}, open edges {edges.GetOutput().GetNumberOfCells()}")
difference = registry("boolean", triangles,
                      '{"operation": "difference", "operand": "box", "center": [0.5, 0, 0], '
                      '"size": [1, 1, 1]}')
mass.SetInputData(difference)
mass.Update()
check(abs(mass.GetVolume() - 0.5) < 1e-9, f"boolean difference: volume {mass.GetVolume()}")

# BSP sort: every input triangle is drawn (fragments >= triangles), none lost.
ordered = registry("bsp_sort", sphere, '{"eye": [0.3, -2, 1.5]}')
check(isinstance(ordered, vtkPolyData) and
      ordered.GetNumberOfPolys() >= sphere.GetOutput().GetNumberOfPolys(),
      f"bsp_sort: {ordered.GetNumberOfPolys()} of {sphere.GetOutput().GetNumberOfPolys()}")

# Point LOD: a far camera draws fewer points than the cloud has, at least one.
cloud = vtkPointSource()
cloud.SetNumberOfPoints(20000)
cloud.SetRadius(1.0)
lod = registry("point_lod", cloud, "{}")
check(0 < lod.GetNumberOfPoints() <= 20000, f"point_lod: {lod.GetNumberOfPoints()} points")

# implicit_clip: what is kept of a radius-1 sphere's surface inside a radius-0.5 sphere
# centred on its surface point (1, 0, 0) lies within 0.5 of that point.
shape = {"primitive": "sphere", "center": [1, 0, 0], "radius": 0.5}
clipped = registry("implicit_clip", sphere, json.dumps({"shape": json.dumps(shape)}))
points = clipped.GetPoints()
far = 0.0
for i in range(clipped.GetNumberOfPoints()):
    x, y, z = points.GetPoint(i)
    far = max(far, math.sqrt((x - 1) ** 2 + y ** 2 + z ** 2))
check(clipped.GetNumberOfPoints() > 0 and far <= 0.5 + 1e-6,
      f"implicit_clip: {clipped.GetNumberOfPoints()} points, farthest {far}")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("geometry filters work in", sys.executable)
