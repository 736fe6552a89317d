#!/usr/bin/env bash
# Fails if any given binary resolves a Qt5 library (ldd), and says which one.
set -u
[ $# -gt 0 ] || { echo "no binaries given"; exit 2; }
bad=0
for bin in "$@"; do
  [ -x "$bin" ] || { echo "missing binary: $bin"; bad=1; continue; }
  if ldd "$bin" | grep -i 'libQt5'; then
    echo "FAIL: $bin links Qt5"
    bad=1
  else
    echo "ok: $(basename "$bin") (Qt5-free)"
  fi
done
exit $bad
