#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The SDK end to end: install Parallax into a scratch prefix, build plugins/example out of tree
# against it (find_package(Parallax COMPONENTS PluginSDK) + parallax_add_plugin), and load the
# result into the installed `parallax`.
# Usage: run_sdk_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 source=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
prefix="$work/prefix"

cmake --install "$build" --prefix "$prefix" > "$work/install.log"
test -f "$prefix/lib/cmake/parallax/ParallaxConfig.cmake"
test -f "$prefix/include/parallax/pxPluginApi.h"

cmake -S "$source/plugins/example" -B "$work/example" -G Ninja \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" > "$work/configure.log"
cmake --build "$work/example" > "$work/build.log"
test -f "$work/example/example.so"

px="$prefix/bin/parallax"
json=$("$px" --plugin-path "$work/example" plugins --json 2> "$work/plugins.err")
/usr/bin/env python3 - "$work/example/example.so" <<PY
import json, sys
records = json.loads('''$json''')["plugins"]
mine = [r for r in records if r["path"] == sys.argv[1]]
assert mine, f"the out-of-tree plugin is not listed: {records}"
r = mine[0]
assert r["status"] == "loaded", r
assert r["readers"] == ["Point list (example plugin)"] and r["filters"] == ["example_wave"], r
print("out-of-tree plugin loaded:", r["path"])
PY
"$px" --plugin-path "$work/example" info --json "$source/plugins/example/data/triangle.pxpts" \
  | grep -q '"points": 4'
"$px" --plugin-path "$work/example" apply "$source/plugins/example/data/triangle.pxpts" \
  --filter example_wave --set amplitude=0.5 -o "$work/wave.vtp" > /dev/null
test -s "$work/wave.vtp"
# The newer contribution kinds from the out-of-tree build: its render pass renders headless,
# its tracker driver and sound source are registered.
"$px" --plugin-path "$work/example" passes | grep -q '^example_posterize .*\[example\]'
"$px" --plugin-path "$work/example" render "$source/data/demo/demo.parallax.json" \
  --pass example_posterize -s 160x90 -o "$work/posterize.png" 2> "$work/render.err"
test -s "$work/posterize.png"
"$px" --plugin-path "$work/example" tracker echo 'example_circle:?count=2' --count 2 | grep -q '^t=0.0167 '
"$px" --plugin-path "$work/example" sound-sources | grep -q '^example_chirp'
echo "SDK test passed"
