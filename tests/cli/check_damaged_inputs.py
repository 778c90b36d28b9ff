#!/usr/bin/env python3
"""Every reader behind `parallax info` on damaged input.

Random bytes under each extension `parallax formats` lists must be refused: exit 2 with one
"parallax: error:" line naming the file. A copy of every test file cut in half (and one cut a
few bytes short) must be read or refused (exit 0 or 2) - never a crash, a hang or a refusal
that does not name the file. The bytes come from a seeded generator, so failures reproduce.

usage: check_damaged_inputs.py PARALLAX TEST_DATA_DIR SCRATCH_DIR
"""
import os
import random
import re
import shutil
import subprocess
import sys

parallax, data, scratch = sys.argv[1], sys.argv[2], sys.argv[3]
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
env = dict(os.environ, DISPLAY="")
failures = []


def info(path, must_refuse):
    name = os.path.basename(path)
    try:
        run = subprocess.run([parallax, "info", path], capture_output=True, text=True,
                             errors="replace", timeout=60, env=env)
    except subprocess.TimeoutExpired:
        failures.append(f"{name}: no answer within 60 s")
        return
    if run.returncode not in (0, 2):
        failures.append(f"{name}: exit {run.returncode} (crash or internal error): "
                        f"{run.stderr[-300:]}")
    elif run.returncode == 2 and not re.search(r"parallax: error: .*" + re.escape(name),
                                               run.stderr):
        failures.append(f"{name}: refused without naming the file: {run.stderr[-300:]}")
    elif must_refuse and run.returncode != 2:
        failures.append(f"{name}: random bytes were accepted: {run.stdout[:200]}")


formats = subprocess.run([parallax, "formats"], capture_output=True, text=True,
                         check=True).stdout
extensions = sorted(set(re.findall(r"\*\.([A-Za-z0-9.]+)", formats)))
if len(extensions) < 15:
    sys.exit(f"parallax formats lists only {len(extensions)} extensions:\n{formats}")

rng = random.Random(20261212)
for ext in extensions:
    path = os.path.join(scratch, "random." + ext)
    with open(path, "wb") as f:
        f.write(b"garbage line\n" + bytes(rng.getrandbits(8) for _ in range(4096)))
    info(path, True)

checked = 0
for root, _, names in os.walk(data):
    for name in sorted(names):
        src = os.path.join(root, name)
        if re.search(r"README|PROVENANCE|\.md$|\.txt$|\.json$", name):
            continue
        size = os.path.getsize(src)
        if size < 64 or size > 4_000_000:
            continue
        with open(src, "rb") as f:
            content = f.read()
        for label, cut in (("half", size // 2), ("short", size - 7)):
            path = os.path.join(scratch, f"{label}-{name}")
            with open(path, "wb") as f:
                f.write(content[:cut])
            info(path, False)
            checked += 1

print(f"{len(extensions)} extensions with random bytes, {checked} truncated copies")
if failures:
    sys.exit("damaged inputs:\n  " + "\n  ".join(failures))
