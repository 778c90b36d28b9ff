#!/usr/bin/env bash
# The one list of Debian 12 packages Parallax needs to build, run and test.
# README.md and .ci/run both call this script. It installs only what is missing.
# Usage: packaging/install-deps.sh [--print]   (--print lists the packages and exits)
set -euo pipefail

PACKAGES=(
  # compiler and build tools
  build-essential cmake ninja-build ccache pkg-config git file
  # VTK 9.1, its Qt integration and Python wrapping
  libvtk9-dev libvtk9-qt-dev python3-vtk9 python3-dev
  # Qt 5 desktop shell
  qtbase5-dev libqt5opengl5-dev qttools5-dev-tools libqt5charts5-dev
  # offscreen rendering and GUI tests
  libosmesa6-dev xvfb xauth x11-utils
  # geometry, point clouds, vision, geodesy, linear algebra
  libopenmesh-dev libpcl-dev libcgal-dev libopencv-dev libgeographiclib-dev libeigen3-dev
  # command line, JSON, tests and benchmarks
  libcli11-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
  # datasets: GDAL/OGR (GPX, GeoJSON, rasters), GDCM's VTK bridge (DICOM), GeographicLib data
  libgdal-dev libvtkgdcm-dev
  # collision peers for the benchmarks (FCL 0.7, Bullet 3.24)
  libfcl-dev libbullet-dev
  # 3-D acoustics: SOFA HRTFs (with the MIT KEMAR set), FFTs, sound files, sound card
  libmysofa-dev libfftw3-dev libsndfile1-dev portaudio19-dev
  # formatting and static analysis
  clang-format-16 clang-tidy-16
  # Debian packages: shlibdeps, AppStream and desktop-file validation
  dpkg-dev appstream desktop-file-utils
)

if [[ "${1:-}" == "--print" ]]; then
  printf '%s\n' "${PACKAGES[@]}"
  exit 0
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#PACKAGES[@]} packages are installed"
  exit 0
fi

SUDO=""
if [[ $(id -u) -ne 0 ]]; then
  SUDO="sudo"
fi

echo "install-deps: installing ${#missing[@]} missing packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
