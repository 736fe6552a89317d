#!/usr/bin/env bash
# Fails if anything under core/ includes a Qt or VTK header or names them in its CMake.
set -u
core=$1
hits=$(grep -rnE '#[[:space:]]*include[[:space:]]*[<"](Q[A-Za-z]+|qt|vtk[A-Za-z0-9]*)' "$core" --include='*.h' --include='*.hpp' --include='*.cpp' || true)
cm=$(grep -rnE 'Qt6::|Qt5::|VTK::|\$\{VTK_LIBRARIES\}' "$core" --include=CMakeLists.txt || true)
if [ -n "$hits$cm" ]; then
  echo "core/ must not depend on Qt or VTK:"
  echo "$hits"
  echo "$cm"
  exit 1
fi
echo "ok: core/ includes no Qt or VTK header"
