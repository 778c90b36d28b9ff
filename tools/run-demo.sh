#!/usr/bin/env bash
# Install the dependencies, build Parallax into build/, and open the desktop app on the
# bundled demo scene. Without a display it says so and renders the demo headless instead.
set -euo pipefail
cd "$(dirname "$0")/.."

packaging/install-deps.sh
cmake --preset default
cmake --build build --parallel "$(nproc)"

if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]]; then
  exec build/bin/parallax "$@"
fi
echo "run-demo: no display available (DISPLAY is not set), so the desktop app cannot open."
echo "run-demo: rendering the demo headless instead:"
echo "  build/bin/parallax render data/demo/demo.parallax.json --output demo.png --size 1280x720"
build/bin/parallax render data/demo/demo.parallax.json --output demo.png --size 1280x720
echo "run-demo: wrote $(pwd)/demo.png"
