#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""C3D parse throughput: Parallax's reader (px-bench-mocap) side by side with ezc3d and py-c3d.

Usage: python3 tests/benchmarks/Mocap/bench_c3d.py BUILD_DIR [--large-mb 200] [--repeats 5]

Every reader runs in its own fresh process per file (timing inside the process, around the
read call only; the median of --repeats reads; peak RSS of that process). Rounds alternate
between the readers so background load hits all of them alike. Peers: ezc3d 1.7.2 and c3d
0.6.0 from PyPI (python3 -m pip install ezc3d==1.7.2 c3d==0.6.0). The large synthetic file is
written with our writer (px-bench-mocap write) into the build folder.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

SHARED = os.path.join(os.path.dirname(__file__), "..", "..", "..", "..", "shared", "data", "mocap")
FILES = [
    "BTKData/Eb015pi.c3d",
    "BTKData/Eb015pr.c3d",
    "BTKData/Eb015si.c3d",
    "BTKData/Eb015vi.c3d",
    "BTKData/Gait.c3d",
    "BTKData/mocap36.c3d",
    "ezc3d-testFiles/BTS.c3d",
    "ezc3d-testFiles/Vicon.c3d",
]

PEER = r"""
import json, resource, statistics, sys, time
kind, path, repeats = sys.argv[1], sys.argv[2], int(sys.argv[3])
times = []
cpu = []
try:
    for _ in range(repeats):
        c0 = time.process_time()
        t0 = time.perf_counter()
        if kind == "ezc3d":
            import ezc3d
            c = ezc3d.c3d(path)
            n = c["data"]["points"].shape[2]
        else:
            import c3d
            with open(path, "rb") as h:
                r = c3d.Reader(h)
                n = 0
                for _, points, analog in r.read_frames():
                    n += 1
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    print(json.dumps({"median_s": statistics.median(times), "cpu_s": statistics.median(cpu),
                      "frames": int(n),
                      "peak_rss_kb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss}))
except Exception as e:  # the peer cannot read this file
    print(json.dumps({"error": type(e).__name__ + ": " + str(e)[:80]}))
"""


def run_ours(tool, path, repeats):
    out = subprocess.run([tool, "read", path, str(repeats)], capture_output=True, text=True)
    if out.returncode != 0:
        return {"error": out.stderr.strip()[:80]}
    return json.loads(out.stdout)


def run_peer(kind, path, repeats):
    out = subprocess.run([sys.executable, "-c", PEER, kind, path, str(repeats)],
                         capture_output=True, text=True)
    try:
        return json.loads(out.stdout.strip().splitlines()[-1])
    except (IndexError, json.JSONDecodeError):
        return {"error": out.stderr.strip()[-80:]}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build")
    parser.add_argument("--large-mb", type=float, default=200.0)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    tool = os.path.join(args.build, "bin", "px-bench-mocap")
    files = [os.path.normpath(os.path.join(SHARED, f)) for f in FILES]
    files = [f for f in files if os.path.exists(f)]
    if args.large_mb > 0:
        large = os.path.join(args.build, "bench-large.c3d")
        markers, channels, per_frame = 100, 32, 10
        frame_bytes = (4 * markers + channels * per_frame) * 4
        frames = int(args.large_mb * 1e6 / frame_bytes)
        subprocess.run([tool, "write", large, str(frames), str(markers), str(channels),
                        str(per_frame)], check=True)
        files.append(large)

    rows = []
    for path in files:
        size = os.path.getsize(path)
        repeats = args.repeats if size < 50e6 else 2
        results = {"ours": [], "ezc3d": [], "py-c3d": []}
        cpu = {"ours": [], "ezc3d": [], "py-c3d": []}
        rss = {}
        errors = {}
        for _ in range(args.rounds):
            for kind in results:
                r = run_ours(tool, path, repeats) if kind == "ours" else run_peer(
                    "ezc3d" if kind == "ezc3d" else "c3d", path, repeats)
                if "error" in r:
                    errors[kind] = r["error"]
                else:
                    results[kind].append(r["median_s"])
                    cpu[kind].append(r["cpu_s"])
                    rss[kind] = max(rss.get(kind, 0), r["peak_rss_kb"])
                    if kind == "ours":
                        rss["decoded"] = r["decoded_bytes"]
        row = {"file": os.path.basename(path), "mb": size / 1e6}
        for kind, times in results.items():
            row[kind] = statistics.median(times) if times else None
            row[kind + "_error"] = errors.get(kind)
            row[kind + "_cpu"] = statistics.median(cpu[kind]) if cpu[kind] else None
        row["rss"] = rss
        rows.append(row)
        print(json.dumps(row), file=sys.stderr)

    print("| file | MB | ours ms | ours MB/s | ezc3d ms | ezc3d MB/s | py-c3d ms | py-c3d MB/s |"
          " ours / ezc3d | ours / py-c3d |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for row in rows:
        def cell(kind):
            t = row[kind]
            if t is None:
                return "fails", "-"
            return "%.2f" % (t * 1e3), "%.0f" % (row["mb"] / t)
        o, e, p = cell("ours"), cell("ezc3d"), cell("py-c3d")
        ratio_e = "%.1fx" % (row["ezc3d"] / row["ours"]) if row["ezc3d"] and row["ours"] else "-"
        ratio_p = "%.1fx" % (row["py-c3d"] / row["ours"]) if row["py-c3d"] and row["ours"] else "-"
        print("| %s | %.2f | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            row["file"], row["mb"], o[0], o[1], e[0], e[1], p[0], p[1], ratio_e, ratio_p))
    print()
    print("CPU time (process CPU seconds per read, median; less sensitive to the shared machine):")
    print()
    print("| file | ours ms | ezc3d ms | py-c3d ms | ours / ezc3d | ours / py-c3d |")
    print("|---|---:|---:|---:|---:|---:|")
    for row in rows:
        o, e, p = row["ours_cpu"], row["ezc3d_cpu"], row["py-c3d_cpu"]
        print("| %s | %s | %s | %s | %s | %s |" % (
            row["file"], "%.2f" % (o * 1e3) if o else "fails",
            "%.2f" % (e * 1e3) if e else "fails", "%.2f" % (p * 1e3) if p else "fails",
            "%.1fx" % (e / o) if e and o else "-", "%.1fx" % (p / o) if p and o else "-"))
    print()
    print("Peak RSS (MB) and decoded data (MB):")
    for row in rows:
        r = row["rss"]
        print("- %s: ours %.0f (decoded %.0f), ezc3d %s, py-c3d %s" % (
            row["file"], r.get("ours", 0) / 1024, r.get("decoded", 0) / 1e6,
            "%.0f" % (r["ezc3d"] / 1024) if "ezc3d" in r else "fails",
            "%.0f" % (r["py-c3d"] / 1024) if "py-c3d" in r else "fails"))
    for row in rows:
        for kind in ("ours", "ezc3d", "py-c3d"):
            if row[kind + "_error"]:
                print("- %s fails on %s: %s" % (kind, row["file"], row[kind + "_error"]))


if __name__ == "__main__":
    main()
