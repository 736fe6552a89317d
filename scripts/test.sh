#!/usr/bin/env bash
# Face Cloner Studio — set up, build and run the whole test suite (what CI runs).
#   scripts/test.sh [ctest options...]
# Runs scripts/setup.sh (packages + build), fetches the real-data test sets from Debian's
# archive (scripts/fetch-test-data.sh), then ctest under a virtual X display (Xvfb):
# the GUI tests and the synthetic renderer need an X server with GLX (Mesa llvmpipe).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="$here/build"

"$here/scripts/setup.sh" --build-dir "$build_dir" --test-clients   # + Blender, oscdump for tests/export
if [ -x "$here/scripts/fetch-test-data.sh" ]; then
  "$here/scripts/fetch-test-data.sh" "$here/tests/data/external"
fi

export QT_XCB_GL_INTEGRATION=xcb_glx   # Debian's VTK uses GLX-based GLEW
export QT_QPA_PLATFORM=xcb
start=$(date +%s)
xvfb-run -a -s "-screen 0 1600x1000x24" \
  ctest --test-dir "$build_dir" --output-on-failure --timeout 300 -j 2 "$@"
echo "test.sh: ctest took $(( $(date +%s) - start )) s"
