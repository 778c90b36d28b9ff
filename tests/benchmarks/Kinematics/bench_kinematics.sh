#!/bin/sh
# Side-by-side run: px-bench-kinematics (C++) and the scipy peer, REPS repetitions each,
# interleaved so both see the same machine load. Usage: bench_kinematics.sh [BUILD_DIR] [REPS]
set -eu
build=${1:-build}
reps=${2:-7}
here=$(dirname "$0")
for i in $(seq "$reps"); do
  echo "== run $i (load $(cut -d' ' -f1 /proc/loadavg))"
  "$build/bin/px-bench-kinematics" --benchmark_min_time=0.5 2>/dev/null |
    grep -E '^BM_' | awk '{ for (i = 1; i <= NF; ++i) if ($i ~ /_per_s=/) print $1, $i }'
  python3 "$here/bench_fit_peer.py" 20000 1 | tail -1
done
