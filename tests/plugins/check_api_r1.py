#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A plugin built against the frozen revision-1 headers loads into today's parallax and its
reader and filter work, next to the example plugin of the current revision."""
import json
import os
import subprocess
import sys
import tempfile

exe, r1_dir, points = sys.argv[1:4]
failures = []


def run(*args):
    r = subprocess.run([exe, "--plugin-path", r1_dir, *args],
                       capture_output=True, text=True, timeout=120)
    if r.returncode != 0:
        failures.append(f"{' '.join(args)}: exit {r.returncode}: {r.stderr}")
    return r


listing = run("plugins", "--json")
if listing.returncode == 0:
    records = {r["name"]: r for r in json.loads(listing.stdout)["plugins"]}
    old = records.get("api_r1")
    if old is None:
        failures.append("the revision-1 plugin is not listed")
    elif old["status"] != "loaded" or old["api_revision"] != 1 or old["sdk_version"] != 1:
        failures.append(f"revision-1 plugin: {old}")
    example = records.get("example")
    if example is None or example["status"] != "loaded" or example["api_revision"] != 3:
        failures.append(f"the example plugin (revision 3) beside it: {example}")
info = run("info", points, "--json")
if info.returncode == 0 and json.loads(info.stdout).get("points") != 3:
    failures.append(f"the revision-1 reader read {info.stdout}")
with tempfile.TemporaryDirectory() as out:
    applied = run("apply", points, "--filter", "api_r1_shift", "--set", "dz=2.5",
                  "-o", os.path.join(out, "shifted.vtp"), "--json")
    if applied.returncode == 0:
        bounds = json.loads(applied.stdout)["bounds"]
        # The three points span x, y in [0, 1] at z = 0; shifted by 2.5 along z.
        if [round(b, 6) for b in bounds] != [0.0, 1.0, 0.0, 1.0, 2.5, 2.5]:
            failures.append(f"shifted bounds {bounds}")
if failures:
    print("\n".join(failures))
    sys.exit(1)
print("the revision-1 plugin loads and works")
