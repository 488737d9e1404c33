#!/usr/bin/env bash
# One conformance case: renders SCENE with povc in POV-Ray 3.7 mode at the scene's size and
# compares the result with POV-Ray's own render ref/NAME.png.
#
#   run-test.sh POVC IMGCOMPARE SCENE.pov REF.png OUTDIR
#
# The size is read from a comment `// povc-test: width=W height=H` in the scene's first 5 lines
# (default 160x120), the same rule as tools/regen-references.sh. Pass rule: at most 0.5 % of the
# pixels differ by more than 2 levels (of 255) in any channel, and the mean absolute difference
# over all channels is at most 0.1 level. On failure the difference image is left in OUTDIR.
set -uo pipefail
if (($# != 5)); then
  echo "usage: run-test.sh POVC IMGCOMPARE SCENE.pov REF.png OUTDIR" >&2
  exit 2
fi
povc=$1 imgcompare=$2 scene=$3 ref=$4 outdir=$5
name=$(basename "$scene" .pov)

w=160 h=120
header=$(head -n 5 "$scene" | grep -m1 -E '^//[[:space:]]*povc-test:' || true)
if [ -n "$header" ]; then
  [[ $header =~ width=([0-9]+) ]] && w=${BASH_REMATCH[1]}
  [[ $header =~ height=([0-9]+) ]] && h=${BASH_REMATCH[1]}
fi

if [ ! -f "$ref" ]; then
  echo "conformance/$name: no reference $ref; make it with tools/regen-references.sh $name"
  exit 1
fi

mkdir -p "$outdir"
out=$outdir/$name.png
diff=$outdir/$name.diff.png
rm -f "$out" "$diff"

echo "povc --render $scene -o $out --width $w --height $h --compat povray37 --quiet"
"$povc" --render "$scene" -o "$out" --width "$w" --height "$h" --compat povray37 --quiet
status=$?
if ((status != 0)); then
  echo "conformance/$name: povc exited with status $status"
  exit 1
fi
if [ ! -s "$out" ]; then
  echo "conformance/$name: povc wrote no image $out"
  exit 1
fi

"$imgcompare" "$out" "$ref" --max-bad-fraction 0.005 --max-mean 0.1 --tolerance 2 --diff "$diff"
status=$?
if ((status == 0)); then
  rm -f "$diff"
  echo "conformance/$name: pass"
else
  echo "conformance/$name: FAIL (povc: $out, POV-Ray: $ref, bad pixels in red: $diff)"
fi
exit "$status"
