#!/usr/bin/env bash
# Install the dependencies, build Parallax into build/, and run the whole test suite.
# This is README.md's test command and what .ci/run calls.
# Options: --no-install (skip packaging/install-deps.sh), --jobs N.
set -euo pipefail
cd "$(dirname "$0")/.."

install=1
jobs=$(nproc)
while [[ $# -gt 0 ]]; do
  case "$1" in
    --no-install) install=0 ;;
    --jobs) jobs="$2"; shift ;;
    *) echo "run-tests.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

if [[ $install -eq 1 ]]; then
  packaging/install-deps.sh
fi

start=$(date +%s)
cmake --preset ci ${PARALLAX_CMAKE_ARGS:-}
cmake --build build --parallel "$jobs"
echo "run-tests: build took $(( $(date +%s) - start )) s"

# The GUI tests need an X server. Start our own Xvfb (xvfb-run -a proved flaky) and wait
# until it accepts connections.
xvfb_pid=""
cleanup() { [[ -n "$xvfb_pid" ]] && kill "$xvfb_pid" 2>/dev/null || true; }
trap cleanup EXIT
if [[ -z "${DISPLAY:-}" ]] || ! xdpyinfo >/dev/null 2>&1; then
  for n in $(seq 90 120); do
    [[ -e /tmp/.X11-unix/X$n || -e /tmp/.X$n-lock ]] && continue
    Xvfb ":$n" -screen 0 1280x1024x24 -nolisten tcp -noreset >/tmp/parallax-xvfb-$n.log 2>&1 &
    xvfb_pid=$!
    for _ in $(seq 1 100); do
      if xdpyinfo -display ":$n" >/dev/null 2>&1; then break; fi
      sleep 0.1
    done
    if xdpyinfo -display ":$n" >/dev/null 2>&1; then
      export DISPLAY=":$n"
      break
    fi
    kill "$xvfb_pid" 2>/dev/null || true
    xvfb_pid=""
  done
  if [[ -z "$xvfb_pid" ]]; then
    echo "run-tests: could not start Xvfb; the GUI tests will fail" >&2
  else
    echo "run-tests: Xvfb running on $DISPLAY"
  fi
fi

status=0
ctest --test-dir build --no-tests=error --output-on-failure --parallel "$jobs" --timeout 600 \
  || status=$?
if [[ $status -ne 0 ]]; then
  echo "run-tests: rerunning the failed tests verbosely"
  ctest --test-dir build --rerun-failed --output-on-failure -V --timeout 600 || true
fi
echo "run-tests: total $(( $(date +%s) - start )) s"
exit $status
