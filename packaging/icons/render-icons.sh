#!/usr/bin/env bash
# Renders packaging/icons/graspbox.svg to the hicolor PNG sizes committed beside it.
# Run once after editing the SVG (needs rsvg-convert from librsvg2-bin); the PNGs are committed,
# so neither the build nor CI needs this script.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
for size in 16 32 48 64 128 256; do
  dir="$here/hicolor/${size}x${size}/apps"
  mkdir -p "$dir"
  rsvg-convert -w "$size" -h "$size" "$here/graspbox.svg" -o "$dir/io.github.graspbox.Graspbox.png"
done
