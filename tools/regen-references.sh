#!/usr/bin/env bash
# Regenerates the conformance references tests/conformance/ref/NAME.png with POV-Ray 3.7.
#
#   tools/regen-references.sh            # every tests/conformance/*.pov
#   tools/regen-references.sh NAME ...   # only these (NAME or NAME.pov or a path)
#
# Each scene is rendered at its own size (a comment `// povc-test: width=W height=H` in
# its first 5 lines, default 160x120) with
#   povray +I<scene> +O<out> +W<w> +H<h> -D -A -GA File_Gamma=1.0 +WT2 +FN
# in a scratch folder under /tmp (POV-Ray's Debian configuration lets it write only below the
# current folder and /tmp). The output is checked to be an 8-bit RGB PNG whose gAMA chunk, if
# any, says gamma 1.0; the time stamp and text chunks are then dropped so that regenerating an
# unchanged scene gives the same bytes.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
dir=$root/tests/conformance
mkdir -p "$dir/ref"

command -v povray > /dev/null || { echo "regen-references: povray is not installed" >&2; exit 2; }
command -v python3 > /dev/null || { echo "regen-references: python3 is not installed" >&2; exit 2; }

scenes=()
if (($#)); then
  for a in "$@"; do
    n=$(basename "$a" .pov)
    [ -f "$dir/$n.pov" ] || { echo "regen-references: no scene $dir/$n.pov" >&2; exit 2; }
    scenes+=("$dir/$n.pov")
  done
else
  shopt -s nullglob
  scenes=("$dir"/*.pov)
fi
((${#scenes[@]})) || { echo "regen-references: no scenes in $dir" >&2; exit 2; }

work=$(mktemp -d /tmp/povc-regen.XXXXXX)
trap 'rm -rf "$work"' EXIT

# Reads width and height from the scene's `// povc-test: width=W height=H` line (one of its
# first 5 lines), default 160x120.
scene_size() {
  local first w=160 h=120
  first=$(head -n 5 "$1" | grep -m1 -E '^//[[:space:]]*povc-test:' || true)
  if [ -n "$first" ]; then
    [[ $first =~ width=([0-9]+) ]] && w=${BASH_REMATCH[1]}
    [[ $first =~ height=([0-9]+) ]] && h=${BASH_REMATCH[1]}
  fi
  echo "$w $h"
}

# Checks that PNG $1 is 8-bit RGB with gamma 1.0 (or untagged), and rewrites it to $2 without
# the tIME/tEXt/zTXt/iTXt chunks.
check_and_clean() {
  python3 - "$1" "$2" << 'EOF'
import struct, sys, zlib
src, dst = sys.argv[1], sys.argv[2]
data = open(src, 'rb').read()
if data[:8] != b'\x89PNG\r\n\x1a\n':
    sys.exit(f'{src}: not a PNG')
out, i = [data[:8]], 8
while i < len(data):
    length = struct.unpack('>I', data[i:i + 4])[0]
    kind = data[i + 4:i + 8]
    body = data[i + 8:i + 8 + length]
    if kind == b'IHDR':
        w, h, depth, ctype = struct.unpack('>IIBB', body[:10])
        if depth != 8 or ctype != 2:
            sys.exit(f'{src}: bit depth {depth}, colour type {ctype}; want 8-bit RGB (type 2)')
    elif kind == b'gAMA':
        g = struct.unpack('>I', body)[0]
        if g != 100000:
            sys.exit(f'{src}: gAMA {g / 100000}; want 1.0 (File_Gamma=1.0)')
    elif kind in (b'sRGB', b'iCCP'):
        sys.exit(f'{src}: unexpected {kind.decode()} chunk')
    if kind not in (b'tIME', b'tEXt', b'zTXt', b'iTXt'):
        out.append(data[i:i + 12 + length])
    i += 12 + length
open(dst, 'wb').write(b''.join(out))
EOF
}

failed=0
for scene in "${scenes[@]}"; do
  name=$(basename "$scene" .pov)
  read -r w h < <(scene_size "$scene")
  rm -rf "${work:?}"/*
  cp "$scene" "$work/$name.pov"
  # Data files the scenes read (height-field images) lie in data/ beside them.
  [ -d "$dir/data" ] && cp -r "$dir/data" "$work/data"
  if ! (cd "$work" && povray +I"$name.pov" +O"$name.png" +W"$w" +H"$h" -D -A -GA \
          File_Gamma=1.0 +WT2 +FN > "$work/log" 2>&1) || [ ! -s "$work/$name.png" ]; then
    echo "FAILED $name: povray did not render it; its messages:" >&2
    (cd "$work" && povray +I"$name.pov" +O"$name.png" +W"$w" +H"$h" -D -A File_Gamma=1.0 \
       +WT2 +FN 2>&1 | sed -n '/\[Parsing/,$p' | grep -v '^Rendered' | tail -n 20) >&2 || true
    failed=1
    continue
  fi
  if ! check_and_clean "$work/$name.png" "$dir/ref/$name.png"; then
    failed=1
    continue
  fi
  echo "ref/$name.png (${w}x${h})"
done

# References whose scene is gone.
for ref in "$dir"/ref/*.png; do
  [ -e "$ref" ] || continue
  n=$(basename "$ref" .png)
  [ -f "$dir/$n.pov" ] || echo "note: $ref has no scene $n.pov (delete it?)" >&2
done
exit "$failed"
