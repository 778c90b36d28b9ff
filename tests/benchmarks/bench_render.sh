#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Whole-process time to a PNG: `parallax render` against two peers that render the same
# geometry offscreen at the same size, interleaved run by run:
#   plain-vtk  build/bin/px-bench-plain-vtk: the scene written out in plain VTK C++, on the same
#              OSMesa window glue (parallax_use_offscreen), no display server
#   python     Debian's VTK 9.1 Python (vtkmodules) with OffScreenRenderingOn, on an Xvfb this
#              script starts (Debian's VTK has no OSMesa window)
# Cases: start-up only (no render), the demo scene, and the 199k-triangle turbine blade from
# ../shared/data (skipped when absent). Prints medians and ratios; see docs/benchmarks.md.
#
# usage: tests/benchmarks/bench_render.sh [BUILD_DIR] [RUNS]
#   BUILD_DIR  build tree with bin/parallax and bin/px-bench-plain-vtk (default: build)
#   RUNS       timed runs per program and case, at least 7 (default: 9)
# environment:
#   PX_BENCH_MAX_LOAD=1.0   wait (60 s steps) until the 1-minute load average is below this
#                           before starting; 0 disables the wait
#   PX_BENCH_MAX_WAIT=30    give up waiting after this many minutes (and say so)
#   PX_BENCH_PYTHON=/usr/bin/python3   interpreter of the Python peer (or /usr/bin/vtkpython-9.0)
#   PX_BENCH_SIZE=1280x720  image size
#   PX_BENCH_BLADE=FILE     the large-mesh case (default ../shared/data/.../turbineblade.ply)
#   PX_BENCH_BREAKDOWN=1    also run each program with --timing and report its in-process
#                           frame and total times (0 to skip)
set -euo pipefail
export LC_ALL=C

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-build}"
runs="${2:-${PX_BENCH_RUNS:-9}}"
[[ "$build" = /* ]] || { [[ -d "$build" ]] && build="$(cd "$build" && pwd)" || build="$root/$build"; }
max_load="${PX_BENCH_MAX_LOAD:-1.0}"
max_wait="${PX_BENCH_MAX_WAIT:-30}"
python="${PX_BENCH_PYTHON:-/usr/bin/python3}"
size="${PX_BENCH_SIZE:-1280x720}"
breakdown="${PX_BENCH_BREAKDOWN:-1}"

parallax="$build/bin/parallax"
plain="$build/bin/px-bench-plain-vtk"
peer_py="$here/px_bench_peer.py"
demo="$root/data/demo/demo.parallax.json"
blade="${PX_BENCH_BLADE:-$root/../shared/data/datasets/meshes/turbineblade.ply}"

die() { echo "bench_render.sh: $*" >&2; exit 1; }
[[ "$runs" =~ ^[0-9]+$ && "$runs" -ge 7 ]] || die "RUNS must be a number >= 7 (got '$runs')"
[[ -x "$parallax" ]] || die "$parallax not found (build first: cmake --build $build)"
[[ -x "$plain" ]] || die "$plain not found (configure with -DPARALLAX_BUILD_BENCHMARKS=ON)"
[[ -x "$python" ]] || die "$python not found (PX_BENCH_PYTHON)"
command -v Xvfb >/dev/null || die "Xvfb not found (apt-get install xvfb)"
command -v xdpyinfo >/dev/null || die "xdpyinfo not found (apt-get install x11-utils)"

work="$(mktemp -d "${TMPDIR:-/tmp}/px-bench-render.XXXXXX")"
xvfb_pid=""
cleanup() {
  if [[ -n "$xvfb_pid" ]]; then
    kill "$xvfb_pid" 2>/dev/null || true
    wait "$xvfb_pid" 2>/dev/null || true
  fi
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# --- an Xvfb of our own for the Python peer ------------------------------------------------
start_xvfb() {
  local n
  for n in $(seq 90 199); do
    [[ -e "/tmp/.X$n-lock" || -e "/tmp/.X11-unix/X$n" ]] && continue
    Xvfb ":$n" -screen 0 1920x1080x24 -nolisten tcp -noreset >"$work/xvfb.log" 2>&1 &
    xvfb_pid=$!
    local i
    for i in $(seq 100); do
      if ! kill -0 "$xvfb_pid" 2>/dev/null; then
        break # lost a race for this display number: try the next one
      fi
      if xdpyinfo -display ":$n" >/dev/null 2>&1; then
        xdisplay=":$n"
        return 0
      fi
      sleep 0.1
    done
    kill "$xvfb_pid" 2>/dev/null || true
    wait "$xvfb_pid" 2>/dev/null || true
    xvfb_pid=""
  done
  return 1
}
xdisplay=""
start_xvfb || die "could not start an Xvfb (see $work/xvfb.log)"
# parallax and the plain peer must not see any display: they render through OSMesa.
unset DISPLAY

# --- wait for a quiet machine --------------------------------------------------------------
load1() { cut -d' ' -f1 /proc/loadavg; }
if [[ "$max_load" != 0 ]]; then
  waited=0
  while awk -v l="$(load1)" -v m="$max_load" 'BEGIN { exit !(l >= m) }'; do
    if ((waited >= max_wait)); then
      echo "WARNING: load still $(load1) after ${max_wait} min; measuring anyway" >&2
      break
    fi
    echo "load $(load1) >= $max_load: waiting 60 s" >&2
    sleep 60
    waited=$((waited + 1))
  done
fi

# --- the machine ---------------------------------------------------------------------------
cpu="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
osmesa="$(dpkg-query -W -f '${Version}' libosmesa6 2>/dev/null || echo unknown)"
vtkver="$(dpkg-query -W -f '${Version}' libvtk9.1 2>/dev/null || echo unknown)"
echo "machine: $(nproc) CPUs, $cpu; libosmesa6 (Mesa llvmpipe) $osmesa; libvtk9.1 $vtkver"
rev="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
if [[ -n "$(git -C "$root" status --porcelain 2>/dev/null | head -1)" ]]; then
  rev+=" + uncommitted changes"
fi
echo "source:  $root at $rev (the build in $build must be up to date with it)"
echo "build:   $build; python peer: $python; Xvfb $xdisplay; size $size; $runs runs each"
if [[ -n "${MESA_SHADER_CACHE_DISABLE:-}" && "${MESA_SHADER_CACHE_DISABLE}" != false ]]; then
  echo "Mesa shader disk cache: DISABLED (MESA_SHADER_CACHE_DISABLE=$MESA_SHADER_CACHE_DISABLE): cold starts"
else
  echo "Mesa shader disk cache: on (warm after the untimed first run)"
fi
echo "load at start: $(cut -d' ' -f1-3 /proc/loadavg)"

# --- running and timing --------------------------------------------------------------------
# run TOOL CASE OUT: runs one program once, prints its wall time in microseconds.
cmdline() { # tool case out -> fills array CMD
  local tool=$1 case=$2 out=$3
  case "$tool/$case" in
    parallax/start) CMD=("$parallax" --version) ;;
    parallax/demo) CMD=("$parallax" render "$demo" --output "$out" --size "$size") ;;
    parallax/blade) CMD=("$parallax" render "$blade" --output "$out" --size "$size") ;;
    plain/start) CMD=("$plain" noop) ;;
    plain/demo) CMD=("$plain" demo "$root/data/demo" --output "$out" --size "$size") ;;
    plain/blade) CMD=("$plain" file "$blade" --output "$out" --size "$size") ;;
    python/start) CMD=("$python" "$peer_py" noop) ;;
    python/demo) CMD=("$python" "$peer_py" demo "$root/data/demo" --output "$out" --size "$size") ;;
    python/blade) CMD=("$python" "$peer_py" file "$blade" --output "$out" --size "$size") ;;
    *) die "internal: no command for $tool/$case" ;;
  esac
}

run_once() { # tool case -> prints microseconds; fails loudly
  local tool=$1 case=$2 out="$work/$1-$2.png" log="$work/$1-$2.log" t0 t1 rc=0
  cmdline "$tool" "$case" "$out"
  rm -f "$out"
  if [[ "$tool" == python ]]; then
    t0=${EPOCHREALTIME/./}
    DISPLAY="$xdisplay" "${CMD[@]}" >"$log" 2>&1 || rc=$?
    t1=${EPOCHREALTIME/./}
  else
    t0=${EPOCHREALTIME/./}
    "${CMD[@]}" >"$log" 2>&1 || rc=$?
    t1=${EPOCHREALTIME/./}
  fi
  if ((rc != 0)) || { [[ "$case" != start ]] && [[ ! -s "$out" ]]; }; then
    echo "bench_render.sh: $tool/$case failed (exit $rc): ${CMD[*]}" >&2
    tail -5 "$log" >&2
    return 1
  fi
  echo $((t1 - t0))
}

median() { # values... -> median (mean of the middle two for an even count)
  printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END {
    if (NR == 0) { print "nan"; exit }
    if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

cases=(start demo)
if [[ -f "$blade" ]]; then
  cases+=(blade)
else
  echo "skipping the turbine blade case: $blade is absent (the ../shared data collection)"
fi
tools=(parallax plain python)
declare -A result

for c in "${cases[@]}"; do
  for t in "${tools[@]}"; do
    run_once "$t" "$c" >/dev/null # warm-up: page cache, Mesa's shader disk cache
  done
  declare -A times=()
  for t in "${tools[@]}"; do times[$t]=""; done
  for ((i = 0; i < runs; i++)); do
    # Rotate the order every round so no program always runs first (or after another one).
    for ((k = 0; k < ${#tools[@]}; k++)); do
      t=${tools[$(((i + k) % ${#tools[@]}))]}
      us=$(run_once "$t" "$c")
      times[$t]+="$(awk -v u="$us" 'BEGIN { printf "%.1f", u / 1000 }') "
    done
  done
  for t in "${tools[@]}"; do
    # shellcheck disable=SC2086
    result[$t/$c]=$(median ${times[$t]})
    echo "  $c/$t ms: ${times[$t]}"
  done
  unset times
done
echo "load at end:   $(cut -d' ' -f1-3 /proc/loadavg)"

# --- do the peers draw the same picture? ----------------------------------------------------
echo
echo "image agreement (pixels differing by more than 8/255, from the last runs):"
for c in "${cases[@]}"; do
  [[ "$c" == start ]] && continue
  for t in plain python; do
    printf '  %-6s parallax vs %-7s ' "$c" "$t:"
    "$plain" compare "$work/parallax-$c.png" "$work/$t-$c.png" || true
  done
done

# --- the table -----------------------------------------------------------------------------
label() {
  case $1 in
    start) echo "start-up only (no render)" ;;
    demo) echo "demo scene $size" ;;
    blade) echo "turbine blade 199k tri $size" ;;
  esac
}
echo
echo "Whole-process wall time, median of $runs interleaved runs (ms); ratio = parallax / peer"
printf '%-32s %10s %10s %10s %12s %12s\n' case parallax plain-vtk python "vs plain" "vs python"
for c in "${cases[@]}"; do
  p=${result[parallax/$c]} q=${result[plain/$c]} y=${result[python/$c]}
  printf '%-32s %10.1f %10.1f %10.1f %12.2f %12.2f\n' "$(label "$c")" "$p" "$q" "$y" \
    "$(awk -v a="$p" -v b="$q" 'BEGIN { print a / b }')" \
    "$(awk -v a="$p" -v b="$y" 'BEGIN { print a / b }')"
done
demo_ms=${result[parallax/demo]}
if awk -v m="$demo_ms" 'BEGIN { exit !(m < 1000) }'; then
  echo "target: parallax render of the demo < 1000 ms: met ($demo_ms ms)"
else
  echo "target: parallax render of the demo < 1000 ms: MISSED ($demo_ms ms)"
fi

# --- where the time goes (each program's own --timing) -------------------------------------
if [[ "$breakdown" == 1 ]]; then
  echo
  echo "In-process times from --timing, median of $runs runs (ms): frame = the first"
  echo "vtkRenderWindow::Render (for python it includes creating the GL context), total ="
  echo "load to PNG (parallax: from scene load; peers: from main / interpreter start)"
  printf '%-32s %-9s %10s %10s %14s\n' case program frame total "process-total"
  for c in "${cases[@]}"; do
    [[ "$c" == start ]] && continue
    for t in "${tools[@]}"; do
      frames=() totals=()
      for ((i = 0; i < runs; i++)); do
        cmdline "$t" "$c" "$work/timing.png"
        if [[ "$t" == python ]]; then
          DISPLAY="$xdisplay" "${CMD[@]}" --timing >"$work/timing.log" 2>&1
        else
          "${CMD[@]}" --timing >"$work/timing.log" 2>&1
        fi
        frames+=("$(awk '/^frame-ms:/ { print $2 }' "$work/timing.log")")
        totals+=("$(awk '/^total-ms:/ { print $2 }' "$work/timing.log")")
      done
      f=$(median "${frames[@]}") tt=$(median "${totals[@]}")
      printf '%-32s %-9s %10.1f %10.1f %14.1f\n' "$(label "$c")" "$t" "$f" "$tt" \
        "${result[$t/$c]}"
    done
  done
fi
