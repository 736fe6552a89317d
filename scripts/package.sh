#!/usr/bin/env bash
# Builds the Debian package of Face Cloner Studio: the two programs and their generated man
# pages and completion in the build folder (configured as scripts/setup.sh does if it is not
# yet), then CPack's DEB generator, whose dependencies dpkg-shlibdeps computes from the
# binaries (packaging/CMakeLists.txt). Prints the path of the .deb:
#   scripts/package.sh [build-dir]      → <build-dir>/packages/facecloner_<version>_<arch>.deb
# Install it with `apt-get install ./<that .deb>` (docs/packaging.md).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
lock=/tmp/fc-build.lock   # the team's build lock: one build at a time on a shared machine
command -v dpkg-shlibdeps >/dev/null || { echo "package.sh: needs dpkg-shlibdeps (apt-get install dpkg-dev)" >&2; exit 1; }
if [ ! -f "$build/CMakeCache.txt" ]; then
  flock "$lock" cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
grep -q '^FC_BUILD_STUDIO:BOOL=ON' "$build/CMakeCache.txt" ||
  { echo "package.sh: $build is configured without the studio (FC_BUILD_STUDIO=OFF); the package needs it" >&2; exit 1; }
flock "$lock" cmake --build "$build" --target facecloner facecloner-studio fc_man_pages
rm -f "$build"/packages/facecloner_*.deb
(cd "$build" && cpack -G DEB -B "$PWD/packages" > packages.log 2>&1) || { cat "$build/packages.log" >&2; exit 1; }
deb=$(ls "$build"/packages/facecloner_*.deb)
echo "package.sh: $deb"
dpkg-deb --field "$deb" Package Version Depends Recommends | sed 's/^/  /'
