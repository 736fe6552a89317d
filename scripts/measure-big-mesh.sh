#!/usr/bin/env bash
# Longest GUI-thread stall while the studio opens a big mesh, and where the time goes
# (docs/reliability.md, "Big meshes"). Runs tests/ui/fc_big_mesh_test under Xvfb once per size.
#   scripts/measure-big-mesh.sh [--build-dir DIR] [--full] SIZE...
# SIZE: a vertex count (5000000: the top 5M vertices, by height, of a 7-level Loop subdivision
# of the default avatar, and the faces among them) or Ln for n levels (L6 ≈ 1.8M, L7 ≈ 7.2M vertices).
# --full draws the whole mesh (no preview): the figure before the display proxy.
# Meshes are generated once into /tmp/fc_big_mesh_*/ (about 100 s for L7).
set -euo pipefail
build=build
full=0
sizes=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-dir) build="$2"; shift 2 ;;
    --full) full=1; shift ;;
    *) sizes+=("$1"); shift ;;
  esac
done
[[ ${#sizes[@]} -gt 0 ]] || sizes=(L6)
exe="$build/tests/ui/fc_big_mesh_test"
[[ -x "$exe" ]] || { echo "no $exe: build the target fc_big_mesh_test first" >&2; exit 2; }
for size in "${sizes[@]}"; do
  env=(QTEST_FUNCTION_TIMEOUT=3000000 FC_STALL_BOUND_MS=100000000 XDG_DATA_HOME=/tmp/fc-bench-data
       XDG_CONFIG_HOME=/tmp/fc-bench-config QT_XCB_GL_INTEGRATION=xcb_glx QT_QPA_PLATFORM=xcb)
  if [[ "$size" == L* ]]; then env+=(FC_BIG_MESH_LEVELS="${size#L}"); else env+=(FC_BIG_MESH_VERTICES="$size"); fi
  [[ $full == 1 ]] && env+=(FC_PREVIEW_ABOVE=2000000000)
  echo "== $size$([[ $full == 1 ]] && echo ' (full mesh drawn)')"
  env "${env[@]}" xvfb-run -a -s "-screen 0 1600x1000x24" "$exe" bigMeshOpensWithoutFreezingAndShowsAPreview 2>&1 |
    grep -E "vertices, .* faces|generated|FAIL|PASS" || true
done
