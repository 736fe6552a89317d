#!/usr/bin/env bash
# Face Cloner Studio — one-step setup on Debian 12 (bookworm):
#   1. installs every Debian package the build, the tests and the studio need (idempotent:
#      apt is only called when something is missing);
#   2. configures and builds the project (Release, Ninja, ccache when present) in build/.
# Run it as root, or as a user with sudo. Safe to run again: it only does what is missing.
#   scripts/setup.sh [--no-build] [--build-dir DIR] [--jobs N] [--test-clients]
# --test-clients also installs the programs the export tests check files in (Blender, liblo's
# oscdump; scripts/test.sh passes it): large, and no part of the build or the studio.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="$here/build"
jobs=$(nproc 2>/dev/null || echo 2)
do_build=1
test_clients=0
while [ $# -gt 0 ]; do
  case "$1" in
    --no-build) do_build=0 ;;
    --build-dir) build_dir=$2; shift ;;
    --jobs) jobs=$2; shift ;;
    --test-clients) test_clients=1 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

packages=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git
  # Qt 6 (widgets, OpenGL widgets, linguist tools for lupdate/lrelease, xcb platform plugin)
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  qt6-qpa-plugins
  # numerics, vision, meshes, rendering
  libopencv-dev opencv-data libeigen3-dev libopenmesh-dev libvtk9-dev nlohmann-json3-dev
  # video files: FFmpeg's libraries, read directly (core/clone/ffmpeg_video_reader.h)
  libavformat-dev libavcodec-dev libavutil-dev libswscale-dev
  # take export and live streaming (core/export): glTF 2.0 writer, OSC over UDP
  libtinygltf-dev liblo-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # headless display for GUI tests and the synthetic renderer (Mesa llvmpipe, GLX)
  xvfb xauth libgl1-mesa-dri libglx-mesa0
  # fonts: Latin and Korean UI text
  fonts-dejavu-core fonts-nanum
  # install and package checks (tests/install, scripts/package.sh): validators, strace, man, dpkg-shlibdeps
  desktop-file-utils appstream strace groff-base dpkg-dev
)
# python3-numpy: Blender's glTF importer imports numpy, and blender only recommends it (installed
# --no-install-recommends, a fresh machine had no numpy and the import test failed).
[ $test_clients -eq 0 ] || packages+=(blender python3-numpy liblo-tools)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup.sh: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
    sudo="sudo"
  fi
  echo "setup.sh: installing ${#missing[@]} Debian package(s): ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -q
  $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup.sh: all ${#packages[@]} Debian packages already installed"
fi

[ $do_build -eq 1 ] || exit 0

echo "setup.sh: configuring and building in $build_dir (Release, $jobs jobs)"
if [ ! -f "$build_dir/build.ninja" ]; then
  cmake -S "$here" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release
else
  cmake "$build_dir" >/dev/null
fi
cmake --build "$build_dir" -j "$jobs"
echo "setup.sh: done. Studio: $build_dir/app/studio/facecloner-studio   CLI: $build_dir/app/facecloner"
