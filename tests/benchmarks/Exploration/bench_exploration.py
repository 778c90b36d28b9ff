#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Time to first frame (whole process, start to PNG written) of `parallax render` against
Debian's VTK 9.1 Python doing the same (px_exploration_peer.py), interleaved run by run:

  blade    the 199k-triangle turbine blade (../shared/data/datasets/meshes/turbineblade.ply)
  cloud    a generated 10-million-point cloud (make_cloud.py), coloured by its Elevation
  headsq   the 64x64x93 int16 head (NRRD), volume-rendered (MR ramp)
  headmr   the 48x62x42 uint8 MR head (MetaImage), volume-rendered (MR ramp)

parallax renders through OSMesa without a display; the peer needs an X server, so this script
starts `Xvfb :67` for it (both end up on Mesa's llvmpipe). Prints medians, min and the ratio
parallax / peer, as a Markdown table.

  bench_exploration.py [--build build] [--runs 7] [--size 800x600] [--cloud /tmp/cloud10m.vtp]
                       [--cases blade,cloud,headsq,headmr] [--python /usr/bin/python3]"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
SHARED = os.path.abspath(os.path.join(ROOT, "..", "shared", "data", "datasets"))


def timed(cmd, env):
    start = time.perf_counter()
    done = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                          check=False)
    elapsed = time.perf_counter() - start
    if done.returncode != 0:
        raise SystemExit(f"failed ({done.returncode}): {' '.join(cmd)}\n"
                         + done.stderr.decode(errors="replace"))
    return elapsed


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--size", default="800x600")
    ap.add_argument("--cloud", default=os.path.join(tempfile.gettempdir(), "cloud10m.vtp"))
    ap.add_argument("--cases", default="blade,cloud,headsq,headmr")
    ap.add_argument("--python", default="/usr/bin/python3")
    ap.add_argument("--display", default=":67")
    args = ap.parse_args()

    parallax = os.path.join(os.path.abspath(args.build), "bin", "parallax")
    peer = [args.python, os.path.join(HERE, "px_exploration_peer.py")]
    if "cloud" in args.cases and not os.path.exists(args.cloud):
        print(f"generating {args.cloud} ...", file=sys.stderr)
        subprocess.run([args.python, os.path.join(HERE, "make_cloud.py"), args.cloud],
                       check=True)
    out = tempfile.mkdtemp(prefix="px-bench-exploration-")
    blade = os.path.join(SHARED, "meshes", "turbineblade.ply")
    headsq = os.path.join(SHARED, "volumes", "headsq", "quarter.nhdr")
    headmr = os.path.join(SHARED, "volumes", "HeadMRVolume.mhd")
    cases = {
        "blade": ([parallax, "render", blade, "-o", f"{out}/p.png", "-s", args.size],
                  peer + ["mesh", blade, f"{out}/q.png", args.size], blade),
        "cloud": ([parallax, "render", args.cloud, "--color-by", "Elevation", "--no-scalar-bar",
                   "-o", f"{out}/p.png", "-s", args.size],
                  peer + ["cloud", args.cloud, "Elevation", f"{out}/q.png", args.size],
                  args.cloud),
        "headsq": ([parallax, "render", headsq, "--volume", "--volume-preset", "mr", "-o",
                    f"{out}/p.png", "-s", args.size],
                   peer + ["volume", headsq, f"{out}/q.png", args.size], headsq),
        "headmr": ([parallax, "render", headmr, "--volume", "--volume-preset", "mr", "-o",
                    f"{out}/p.png", "-s", args.size],
                   peer + ["volume", headmr, f"{out}/q.png", args.size], headmr),
    }
    wanted = [c for c in args.cases.split(",") if c in cases and os.path.exists(cases[c][2])]

    xvfb = subprocess.Popen(["Xvfb", args.display, "-screen", "0", "1280x1024x24", "-noreset"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        time.sleep(1.5)
        env_p = dict(os.environ, DISPLAY="")
        env_q = dict(os.environ, DISPLAY=args.display)
        times = {c: ([], []) for c in wanted}
        for c in wanted:  # warm the file cache once, untimed
            timed(cases[c][0], env_p)
            timed(cases[c][1], env_q)
        for _ in range(args.runs):
            for c in wanted:
                times[c][0].append(timed(cases[c][0], env_p))
                times[c][1].append(timed(cases[c][1], env_q))
    finally:
        xvfb.terminate()
        xvfb.wait()

    load = os.getloadavg()[0]
    print(f"| case | parallax median (min) s | VTK Python median (min) s | ratio parallax/peer |")
    print("|---|---:|---:|---:|")
    for c in wanted:
        p, q = times[c]
        print(f"| {c} | {statistics.median(p):.3f} ({min(p):.3f}) | "
              f"{statistics.median(q):.3f} ({min(q):.3f}) | "
              f"{statistics.median(p) / statistics.median(q):.2f} |")
    print(f"\n{args.runs} interleaved runs per program and case, size {args.size}, "
          f"1-min load average at the end {load:.2f}")


if __name__ == "__main__":
    main()
