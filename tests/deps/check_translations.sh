#!/usr/bin/env bash
# The Korean translation is complete: lupdate over the studio's sources into a copy of the
# .ts finds no string without a finished translation. Args: lupdate, ts file, the lupdate
# project description qt_add_translations writes at configure time (.cmake: the same sources
# and include paths as the build), cmake, and Qt's GenerateLUpdateProject.cmake (turns it into
# the JSON lupdate reads; Qt does that only when the update_translations target runs).
set -u
lupdate=$1; ts=$2; project_cmake=$3; cmake=$4; generator=$5
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp "$ts" "$tmp/check.ts"
project="$tmp/project.json"
"$cmake" "-DIN_FILE=$project_cmake" "-DOUT_FILE=$project" -P "$generator" || { echo "could not generate the lupdate project"; exit 1; }
"$lupdate" -silent -no-obsolete -locations none -project "$project" -ts "$tmp/check.ts" >/dev/null 2>&1 || { echo "lupdate failed"; exit 1; }
missing=$(grep -c 'type="unfinished"' "$tmp/check.ts")
total=$(grep -c '<source>' "$tmp/check.ts")
if [ "$missing" -ne 0 ]; then
  echo "FAIL: $missing of $total strings have no finished translation in $(basename "$ts"):"
  grep -B3 'type="unfinished"' "$tmp/check.ts" | grep '<source>' | sed 's/^ */  /'
  exit 1
fi
echo "ok: all $total strings translated in $(basename "$ts")"
