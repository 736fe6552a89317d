#!/usr/bin/env bash
# Renders the hicolor PNG sizes of the icon from its SVG (packaging/icons/). The PNGs are
# committed so a build needs no SVG renderer; rerun this after editing the SVG.
# Needs rsvg-convert (Debian package librsvg2-bin).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
svg="$here/icons/org.facecloner.Studio.svg"
command -v rsvg-convert >/dev/null || { echo "render-icons.sh: needs rsvg-convert (apt-get install librsvg2-bin)" >&2; exit 1; }
for size in 16 24 32 48 64 128 256 512; do
  mkdir -p "$here/icons/${size}x${size}"
  rsvg-convert -w "$size" -h "$size" "$svg" -o "$here/icons/${size}x${size}/org.facecloner.Studio.png"
done
echo "render-icons.sh: wrote $(ls -d "$here"/icons/*x*/ | wc -l) sizes"
