#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Files written by `parallax export` (DEC and Intel, float and int16, rotations) read by
ezc3d (pinned 1.7.2) give the same values as ezc3d's reading of the originals.

ezc3d cannot read MIPS; our MIPS output (float and int16) is read by py-c3d (c3d 0.6.0) when
it is installed and compared with ezc3d's reading of the original.
Exit 77 (ctest SKIP_RETURN_CODE) when ezc3d or numpy is not installed.

usage: ezc3d_roundtrip.py PARALLAX_EXE OUT_DIR TEST_DATA_DIR SHARED_DATA_DIR
"""
import os
import subprocess
import sys

try:
    import ezc3d
    import numpy as np
except ImportError as e:
    print(f"skipped: {e}")
    sys.exit(77)

exe, out, data, shared = sys.argv[1:5]
os.makedirs(out, exist_ok=True)
failures = []


def export(src, dst, *options):
    subprocess.run([exe, "export", src, "-o", dst, *options], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)


def compare(name, a, b, key, atol, dec=False):
    x, y = a["data"][key], b["data"][key]
    if x.shape != y.shape:
        failures.append(f"{name}: {key} shape {x.shape} != {y.shape}")
        return
    if key == "points":
        x, y = x[:3], y[:3]
    if key == "rotations":
        x, y = x[:3], y[:3]
        if dec:
            # VAX floats have no NaN: our DEC writer stores invalid samples as 0 (reliability
            # -1 marks them); they must be exactly that, the rest must agree.
            invalid = np.isnan(x)
            if not np.all(y[invalid] == 0.0):
                failures.append(f"{name}: invalid rotation samples are not 0 in DEC")
            y = np.where(invalid, np.nan, y)
    same_nan = np.array_equal(np.isnan(x), np.isnan(y))
    if not same_nan:
        failures.append(f"{name}: {key} invalid samples differ "
                        f"({np.isnan(x).sum()} vs {np.isnan(y).sum()})")
        return
    diff = np.nanmax(np.abs(x - y)) if x.size and not np.isnan(x).all() else 0.0
    if diff > atol:
        failures.append(f"{name}: {key} differ by {diff} > {atol}")
    print(f"{name}: {key} {x.shape} max difference {diff:.3g}")


original = ezc3d.c3d(os.path.join(data, "Mocap", "Eb015pi.c3d"))
scale = abs(original["parameters"]["POINT"]["SCALE"]["value"][0])
for processor in ("intel", "dec"):
    for storage in ("float", "int16"):
        name = f"Eb015pi-{processor}-{storage}.c3d"
        path = os.path.join(out, name)
        export(os.path.join(data, "Mocap", "Eb015pi.c3d"), path,
               "--processor", processor, "--storage", storage)
        copy = ezc3d.c3d(path)
        if copy["parameters"]["POINT"]["USED"]["value"][0] != 26:
            failures.append(f"{name}: POINT:USED")
        # int16 from the same int16 counts: exact; float: float precision.
        compare(name, original, copy, "points", 1e-3)
        compare(name, original, copy, "analogs", 1e-4)

try:
    import c3d as pyc3d
except ImportError:
    pyc3d = None
    print("MIPS check skipped: py-c3d (c3d) not installed")
if pyc3d is not None:
    reference = original["data"]["points"][:3]  # 3 x 26 x 450, NaN where invalid
    for storage in ("float", "int16"):
        name = f"Eb015pi-mips-{storage}.c3d"
        path = os.path.join(out, name)
        export(os.path.join(data, "Mocap", "Eb015pi.c3d"), path,
               "--processor", "mips", "--storage", storage)
        with open(path, "rb") as handle:
            reader = pyc3d.Reader(handle)
            frames = [points for _, points, _ in reader.read_frames()]
        got = np.stack([f[:, :3] for f in frames], axis=2).transpose(1, 0, 2)  # 3 x 26 x n
        invalid = np.stack([f[:, 3] < 0 for f in frames], axis=1)  # 26 x n
        if got.shape != reference.shape:
            failures.append(f"{name}: py-c3d shape {got.shape} != {reference.shape}")
            continue
        if not np.array_equal(invalid, np.isnan(reference[0])):
            failures.append(f"{name}: py-c3d invalid samples differ")
            continue
        diff = np.nanmax(np.abs(np.where(invalid, np.nan, got) - reference))
        print(f"{name} (py-c3d): points {got.shape} max difference {diff:.3g}")
        if diff > 1e-3:
            failures.append(f"{name}: py-c3d points differ by {diff}")

rotation_file = os.path.join(shared, "mocap", "ezc3d-testFiles", "C3DRotationExample.c3d")
if os.path.exists(rotation_file):
    rot = ezc3d.c3d(rotation_file)
    for processor in ("intel", "dec"):
        name = f"rotations-{processor}.c3d"
        path = os.path.join(out, name)
        export(rotation_file, path, "--processor", processor)
        compare(name, rot, ezc3d.c3d(path), "rotations", 1e-6, dec=processor == "dec")
else:
    print(f"rotation check skipped: {rotation_file} absent")

print(f"ezc3d {ezc3d.__version__ if hasattr(ezc3d, '__version__') else '(version unknown)'}")
if failures:
    print("\n".join(failures))
    sys.exit(1)
print("all files agree")
