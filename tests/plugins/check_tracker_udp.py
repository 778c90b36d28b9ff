#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""`parallax tracker echo opentrack:...` prints the poses of real UDP datagrams.

Starts the CLI on a free localhost port (port 0: the driver reports the one it bound), sends
OpenTrack "UDP over network" datagrams (six little-endian doubles: x, y, z in cm, yaw, pitch,
roll in degrees) plus a malformed one, and checks the printed poses and the warning.
"""
import json
import re
import socket
import struct
import subprocess
import sys
import time

exe = sys.argv[1]
proc = subprocess.Popen([exe, "tracker", "echo", "opentrack:127.0.0.1:0?origin=0,1.6,0.6",
                         "--count", "3", "--timeout", "20", "--json"],
                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
port = None
deadline = time.time() + 30
while port is None and time.time() < deadline:
    line = proc.stderr.readline()
    if not line:
        break
    m = re.search(r"listening for OpenTrack UDP on port (\d+)", line)
    if m:
        port = int(m.group(1))
if port is None:
    proc.kill()
    sys.exit(f"no 'listening' line from parallax: {proc.communicate()}")

poses = [(10.0, -5.0, 20.0, 30.0, 15.0, -4.0), (0.0, 0.0, 0.0, -90.0, 0.0, 0.0),
         (-25.0, 10.0, -60.0, 0.5, -45.0, 180.0)]
with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
    s.sendto(b"\0" * 40, ("127.0.0.1", port))  # wrong size: dropped with a warning
    for p in poses:
        s.sendto(struct.pack("<6d", *p), ("127.0.0.1", port))
try:
    out, err = proc.communicate(timeout=30)
except subprocess.TimeoutExpired:
    proc.kill()
    sys.exit("parallax did not finish after three poses")
if proc.returncode != 0:
    sys.exit(f"exit {proc.returncode}: {err}")
got = [json.loads(line) for line in out.splitlines() if line.strip()]
failures = []
if len(got) != 3:
    failures.append(f"expected 3 poses, got {len(got)}: {out!r}")
for sent, pose in zip(poses, got):
    expect = [0.0 + sent[0] / 100, 1.6 + sent[1] / 100, 0.6 + sent[2] / 100]
    if any(abs(a - b) > 1e-12 for a, b in zip(pose["position"], expect)):
        failures.append(f"position {pose['position']} != {expect}")
    if (pose["yaw"], pose["pitch"], pose["roll"]) != sent[3:]:
        failures.append(f"angles {pose} != {sent[3:]}")
if "dropped a datagram of 40 bytes" not in err:
    failures.append(f"no warning about the 40-byte datagram: {err!r}")
if failures:
    print("\n".join(failures))
    sys.exit(1)
print("three OpenTrack datagrams echoed; the malformed one reported")
