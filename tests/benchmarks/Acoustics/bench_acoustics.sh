#!/usr/bin/env bash
# Runs px-bench-acoustics (REPS repetitions, medians) and its Python peer side by side.
# Usage: tests/benchmarks/Acoustics/bench_acoustics.sh [BUILD_DIR (default build)] [REPS (default 7)]
set -euo pipefail
cd "$(dirname "$0")/../../.."
build=${1:-build}
reps=${2:-7}
echo "load before: $(cat /proc/loadavg)"
"$build/bin/px-bench-acoustics" --benchmark_repetitions="$reps" --benchmark_min_time=0.2 \
  --benchmark_report_aggregates_only=true 2>&1 | grep -v '_mean\|_stddev\|_cv'
python3 tests/benchmarks/Acoustics/px_bench_acoustics_peer.py "$reps"
echo "load after: $(cat /proc/loadavg)"
