#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Start-up with and without 20 extra plugins, medians of N runs (default 7), side by side:
#   `parallax formats` (process start, plugin scan and load, registries) and
#   `parallax-gui --timing --screenshot` (time to the first frame; needs DISPLAY or starts Xvfb).
# Usage: tests/benchmarks/plugins/bench_plugins.sh [BUILD_DIR] [N]
set -euo pipefail
build=${1:-build}
n=${2:-7}
twenty="$build/tests/benchmarks/plugins/twenty"
[[ -d "$twenty" ]] || { echo "build px-bench-plugins first (ninja -C $build px-bench-plugins)" >&2; exit 2; }
if [[ -z "${DISPLAY:-}" ]]; then
  Xvfb :93 -screen 0 1280x1024x24 -noreset > /dev/null 2>&1 &
  xvfb=$!
  trap 'kill $xvfb' EXIT
  export DISPLAY=:93
  sleep 2
fi
median() { sort -n | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
ms() { local s e; s=$(date +%s%N); "$@" > /dev/null 2>&1; e=$(date +%s%N); echo $(( (e - s) / 1000000 )); }
export PARALLAX_GUI_NONINTERACTIVE=1 XDG_CONFIG_HOME=$(mktemp -d)
for label in "1 plugin (example)" "21 plugins"; do
  extra=()
  [[ "$label" == 21* ]] && extra=(--plugin-path "$twenty")
  cli=$(for i in $(seq "$n"); do ms "$build/bin/parallax" "${extra[@]}" formats; done | median)
  gui=$(for i in $(seq "$n"); do
    "$build/bin/parallax-gui" "${extra[@]}" --timing --screenshot /tmp/px-bench-plugins.png \
      | sed -n 's/^first-frame-ms: //p'
  done | median)
  printf '%-20s  parallax formats: %6s ms   parallax-gui first frame: %6s ms\n' "$label" "$cli" "$gui"
done
# Python-authored filters: `parallax filters` without and with one *.py script on the plugin
# path (the python_filters plugin starts the embedded interpreter and imports vtkmodules).
scripts="$(dirname "$0")/../../../plugins/python/examples"
if [[ -f "$build/lib/parallax/plugins/python_filters.so" ]]; then
  none=$(for i in $(seq "$n"); do ms "$build/bin/parallax" filters; done | median)
  one=$(for i in $(seq "$n"); do ms "$build/bin/parallax" --plugin-path "$scripts" filters; done | median)
  printf '%-20s  parallax filters: %6s ms   with one Python filter script: %6s ms\n' \
    "python_filters" "$none" "$one"
fi
