#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Peer of px-bench-kinematics BM_FitRigid*: scipy's Rotation.align_vectors in a Python loop
over the same 4-marker segment frames (centroids removed per frame, as a user would write
it). Prints segment-frames per second for each repetition and the median. Times are process
CPU time (time.process_time), like Google Benchmark's default, so the ratio is per core and
less sensitive to other processes on a shared machine."""
import statistics
import sys
import time

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

FRAMES = int(sys.argv[1]) if len(sys.argv) > 1 else 20000
REPS = int(sys.argv[2]) if len(sys.argv) > 2 else 5

x = np.array([[0, 0, 0], [100, 0, 0], [0, 80, 0], [20, 30, 60]], dtype=float)
rng = np.random.default_rng(1)
a = 0.001 * np.arange(FRAMES)
c, s = np.cos(a), np.sin(a)
y = np.empty((FRAMES, 4, 3))
y[:, :, 0] = c[:, None] * x[:, 0] - s[:, None] * x[:, 1] + 500
y[:, :, 1] = s[:, None] * x[:, 0] + c[:, None] * x[:, 1] - 200
y[:, :, 2] = x[:, 2] + 950
y += rng.normal(0.0, 0.5, y.shape)

rates = []
for _ in range(REPS):
    start = time.process_time()
    xm = x.mean(axis=0)
    for f in range(FRAMES):
        yf = y[f]
        ym = yf.mean(axis=0)
        rot, _rssd = Rotation.align_vectors(yf - ym, x - xm)
        r = rot.as_matrix()
        p = ym - r @ xm
    rates.append(FRAMES / (time.process_time() - start))
print(f"scipy {scipy.__version__} numpy {np.__version__}")
print("scipy align_vectors loop: " + " ".join(f"{r:.0f}" for r in rates))
print(f"median segment_frames_per_s {statistics.median(rates):.0f}")
