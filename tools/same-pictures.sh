#!/usr/bin/env bash
# Renders the same scenes with two povc binaries and fails unless every image is the same byte
# for byte: for two builds that must not change a picture (CI: the default build against
# -DPOVC_SIMD=OFF's portable code). The scenes: the showcase (scenes/*.pov) in both rule sets,
# every conformance scene at its own size, and bench/gen_scenes.py's 20,000-object field and
# glass scene (deep and refraction-heavy trees).
#
#   bash tools/same-pictures.sh POVC_A POVC_B
set -euo pipefail
if (($# != 2)); then
  echo "usage: bash tools/same-pictures.sh POVC_A POVC_B" >&2
  exit 2
fi
a=$(realpath "$1")
b=$(realpath "$2")
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

python3 bench/gen_scenes.py field 20000 > "$work/field_20000.pov"
python3 bench/gen_scenes.py glass 500 > "$work/glass_500.pov"

compared=0 differ=0
# render NAME SCENE OPTIONS...: one picture from each binary, compared.
render() {
  local name=$1 scene=$2
  shift 2
  "$a" --render "$scene" -o "$work/$name.a.png" --quiet "$@"
  "$b" --render "$scene" -o "$work/$name.b.png" --quiet "$@"
  compared=$((compared + 1))
  if ! cmp -s "$work/$name.a.png" "$work/$name.b.png"; then
    echo "same-pictures: $name differs ($scene $*)" >&2
    differ=$((differ + 1))
  fi
}

for scene in scenes/*.pov; do
  name=$(basename "$scene" .pov)
  render "showcase.$name" "$scene" -W 256 -H 256
  render "showcase.$name.povray37" "$scene" -W 256 -H 256 --compat povray37
done
for scene in tests/conformance/*.pov; do
  name=$(basename "$scene" .pov)
  w=160 h=120  # the size rule of tests/conformance/run-test.sh
  header=$(head -n 5 "$scene" | grep -m1 -E '^//[[:space:]]*povc-test:' || true)
  [[ $header =~ width=([0-9]+) ]] && w=${BASH_REMATCH[1]}
  [[ $header =~ height=([0-9]+) ]] && h=${BASH_REMATCH[1]}
  render "conformance.$name" "$scene" -W "$w" -H "$h" --compat povray37
done
render field_20000 "$work/field_20000.pov" -W 512 -H 384 --compat povray37
render glass_500 "$work/glass_500.pov" -W 512 -H 384 --compat povray37

if ((differ)); then
  echo "same-pictures: $differ of $compared pictures differ" >&2
  exit 1
fi
echo "same-pictures: all $compared pictures the same"
