#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The feature modules' VTK classes in Debian's python3: a region octree of a sphere brackets
its volume, a C3D trial reads with its frame and marker counts (PROVENANCE.md values)."""
import math
import sys

import parallax
from vtkmodules.vtkFiltersSources import vtkSphereSource

data = sys.argv[1]
failures = []

sphere = vtkSphereSource()
sphere.SetRadius(1.0)
sphere.SetThetaResolution(48)
sphere.SetPhiResolution(24)
sphere.Update()
octree = parallax.vtkPxOctreeFilter()
octree.SetInputData(sphere.GetOutput())
octree.SetMaxDepth(5)
octree.Update()
inside = octree.GetBlackVolume()
upper = inside + octree.GetPartialVolume()
# The polyhedron is inside the unit sphere and close to it.
if not (0.0 < inside < 4.0 / 3.0 * math.pi < upper + 1e-9) or octree.GetNumberOfPartialLeaves() == 0:
    failures.append(f"octree: black {inside}, black+partial {upper}, "
                    f"partial leaves {octree.GetNumberOfPartialLeaves()}")

trial = parallax.vtkPxMarkerTrialReader()
trial.SetFileName(f"{data}/Mocap/Eb015pi.c3d")
trial.Update()
if trial.GetNumberOfFrames() != 450 or trial.GetNumberOfMarkers() != 26:
    failures.append(f"c3d: {trial.GetNumberOfFrames()} frames, {trial.GetNumberOfMarkers()} markers")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("feature modules work in", sys.executable)
