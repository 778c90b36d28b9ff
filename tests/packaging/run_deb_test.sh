#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The Debian packages end to end: build them with CPack from this build, check their control
# data, unpack them into a scratch root (dpkg -x) and run the installed tree there: --version,
# a headless render, the example plugin, `import parallax`. Also validates the desktop file
# and the AppStream metainfo.
# Usage: run_deb_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 source=$2 work=$3
rm -rf "$work"
mkdir -p "$work/root"

desktop-file-validate "$source/packaging/parallax.desktop"
appstreamcli validate --no-net "$source/packaging/org.parallax.Parallax.metainfo.xml" > /dev/null

cpack --config "$build/CPackConfig.cmake" -G DEB -B "$work/packages" > "$work/cpack.log"
shopt -s nullglob
debs=("$work"/packages/*.deb)
names=()
for deb in "${debs[@]}"; do
  names+=("$(dpkg-deb -f "$deb" Package)")
done
for want in parallax parallax-dev python3-parallax; do
  if [[ " ${names[*]} " != *" $want "* ]]; then
    echo "missing package $want (built: ${names[*]})" >&2
    exit 1
  fi
done
app=$(ls "$work"/packages/parallax_*.deb)
depends=$(dpkg-deb -f "$app" Depends)
# dpkg-shlibdeps computed the runtime dependencies from the binaries.
for lib in libvtk9.1 libqt5widgets5 libc6; do
  [[ "$depends" == *"$lib"* ]] || { echo "parallax Depends lacks $lib: $depends" >&2; exit 1; }
done
dpkg-deb -c "$app" > "$work/contents.txt"
for f in usr/share/mime/packages/parallax.xml usr/share/mime/packages/parallax-plugin-example.xml \
  usr/share/metainfo/org.parallax.Parallax.metainfo.xml \
  usr/share/applications/parallax.desktop parallax/plugins/example.so; do
  grep -q "$f" "$work/contents.txt" || { echo "parallax lacks $f" >&2; exit 1; }
done
for deb in "${debs[@]}"; do
  dpkg -x "$deb" "$work/root"
done

px=$(find "$work/root" -path '*/bin/parallax' -type f | head -1)
"$px" --version > "$work/version.txt"
grep -q "^parallax [0-9]" "$work/version.txt"
demo=$(find "$work/root" -name demo.parallax.json | head -1)
DISPLAY= "$px" render "$demo" --output "$work/demo.png" --size 320x180
test -s "$work/demo.png"
"$px" plugins --json > "$work/plugins.json"
grep -q '"status": "loaded"' "$work/plugins.json"
site=$(find "$work/root" -type d -name dist-packages | head -1)
PYTHONPATH="$site" /usr/bin/python3 -c "import parallax; print('python', parallax.__version__)"
echo "Debian packages passed: ${names[*]}"
