#!/usr/bin/env bash
# Renders every showcase scene (scenes/*.pov) at 512x512 into scenes/images/NAME.png: the
# pictures the README shows. Usage: tools/render-showcase.sh [POVC] [extra povc options...]
set -euo pipefail
cd "$(dirname "$0")/.."
povc=${1:-build/tools/povc}
shift || true
mkdir -p scenes/images
for scene in scenes/*.pov; do
  name=$(basename "$scene" .pov)
  start=$(date +%s%N)
  "$povc" --render "$scene" -o "scenes/images/$name.png" --width 512 --height 512 --quiet "$@"
  printf '%-12s scenes/images/%s.png  %d ms\n' "$name" "$name" $((($(date +%s%N) - start) / 1000000))
done
