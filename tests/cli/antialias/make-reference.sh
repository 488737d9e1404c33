#!/usr/bin/env bash
# Makes ref/aa_edges.png, POV-Ray 3.7's own render of aa_edges.pov with antialiasing method 1,
# threshold 0.3, depth 3 (the default) and jitter off, for cli/antialias:
#   povray +Iaa_edges.pov +Oaa_edges.png +W160 +H120 -D +A0.3 -J -GA File_Gamma=1.0 +WT2 +FN
# (in a scratch folder under /tmp: Debian's POV-Ray writes only below the current folder and
# /tmp), then drops the PNG's time and text chunks so that the same scene gives the same bytes.
# Never make the reference with povc.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d /tmp/povc-aa-ref.XXXXXX)
trap 'rm -rf "$work"' EXIT
cp "$here/aa_edges.pov" "$work/"
(cd "$work" && povray +Iaa_edges.pov +Oaa_edges.png +W160 +H120 -D +A0.3 -J -GA File_Gamma=1.0 +WT2 +FN \
  > log.txt 2>&1) || { cat "$work/log.txt" >&2; exit 1; }
mkdir -p "$here/ref"
python3 - "$work/aa_edges.png" "$here/ref/aa_edges.png" << 'PY'
import struct, sys
data = open(sys.argv[1], 'rb').read()
out, i = [data[:8]], 8
while i < len(data):
    n, kind = struct.unpack('>I4s', data[i:i + 8])
    if kind not in (b'tIME', b'tEXt', b'zTXt', b'iTXt'):
        out.append(data[i:i + 12 + n])
    i += 12 + n
open(sys.argv[2], 'wb').write(b''.join(out))
PY
echo "ref/aa_edges.png"
