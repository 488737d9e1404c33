#!/usr/bin/env bash
# End-to-end test of tools/sample-scenes.sh on a made-up examples folder: one scene for each
# outcome, the files it writes, POV-Ray's cache and --compare. Stand-ins wrap povc and povray
# to crash, hang, differ a little or a lot, or fail on the scenes named so; the rest is real.
# Usage: samples_test.sh POVC IMGCOMPARE   (exit 77: skipped, POV-Ray is not installed)
set -u
povc=$(realpath "$1") imgcompare=$(realpath "$2")
script=$(cd "$(dirname "$0")/../.." && pwd)/tools/sample-scenes.sh
command -v povray > /dev/null || { echo "skipped: povray is not installed"; exit 77; }
work=$(mktemp -d /tmp/povc-samples-test.XXXXXX)  # under /tmp: POV-Ray may read there
trap 'rm -rf "$work"' EXIT
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

ex=$work/examples
mkdir -p "$ex/objects" "$ex/bad"
sphere='#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at <0, 0, 0> }
light_source { <-4, 5, -6> color rgb <1, 1, 1> }'
printf '%s\nsphere { <0, 0, 0>, 1.1 pigment { color rgb <0.9, 0.45, 0.1> } }\n' "$sphere" > "$ex/objects/sphere.pov"
cp "$ex/objects/sphere.pov" "$ex/differs.pov"
cp "$ex/objects/sphere.pov" "$ex/noref.pov"
# A dim mirror sphere over a few % of the picture: rendered without reflections, it is close.
printf '%s\nbackground { color rgb 1 }
sphere { <0, 0, 0>, 1.1 pigment { color rgb <0.9, 0.45, 0.1> } }
sphere { <1.2, 0.6, -1.8>, 0.25 pigment { color rgb 0.5 } finish { reflection 0.05 } }\n' "$sphere" > "$ex/close.pov"
printf '%s\novus { 1, 0.65 pigment { color rgb 1 } }\n' "$sphere" > "$ex/objects/iso.pov"
printf 'sphere { <0, 0, 0>, 1 pigment { color Undeclared } }\n' > "$ex/bad/undeclared.pov"
cp "$ex/objects/sphere.pov" "$ex/bad/crash.pov"
cp "$ex/objects/sphere.pov" "$ex/bad/hang.pov"

cat > "$work/povc" << EOF
#!/usr/bin/env bash
ulimit -c 0
args=("\$@")
case " \$* " in
  *" crash.pov "*) kill -SEGV \$\$ ;;
  *" hang.pov "*) exec sleep 60 ;;
  *" differs.pov "*) args=("\${args[@]/povray37/assignment}") ;;
  *" --render close.pov "*) args+=(--max-depth 1) ;;
esac
exec "$povc" "\${args[@]}"
EOF
# Logs each call, so that the test sees which references came from the cache. With -GA
# POV-Ray prints no error, as the real one does.
cat > "$work/povray" << EOF
#!/usr/bin/env bash
echo "\$*" >> "$work/povray.log"
case " \$* " in
  *"/noref.pov "*" -GA "*) exit 1 ;;
  *"/noref.pov "*) echo "File 'noref.pov' line 1: Parse Error: made up" >&2; exit 1 ;;
esac
exec povray "\$@"
EOF
chmod +x "$work/povc" "$work/povray"

run() {  # run NAME ARGS...: the script on the examples, its stdout in NAME.out; ends the test if it fails
  local name=$1
  shift
  (cd "$work" && bash "$script" --examples "$ex" --povc "$work/povc" --povray "$work/povray" \
     --imgcompare "$imgcompare" --cache "$work/cache" -W 64 -H 48 --check-timeout 2 "$@" \
     > "$name.out" 2> "$name.err")
  local status=$?
  if ((status != 0)); then
    echo "FAIL: run $name exited $status; stderr: $(tail -n 5 "$work/$name.err")"
    exit 1
  fi
}
field() {  # field TSV SCENE COLUMN
  awk -F'\t' -v s="$2" -v c="$3" 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    $1 == s { print $col[c] }' "$1"
}
expect() {  # expect TSV SCENE COLUMN VALUE
  local got
  got=$(field "$1" "$2" "$3")
  [ "$got" = "$4" ] || fail "$(basename "$1"): $2's $3 is '$got', expected '$4'"
}

run first -o "$work/out/first.md" --images "$work/images"
tsv=$work/out/first.tsv
[ -s "$work/out/first.md" ] || fail "no Markdown table written"
[ -s "$tsv" ] || fail "no TSV written"
for want in "objects/sphere.pov match" "close.pov close" "differs.pov differs" "noref.pov no reference" \
  "bad/undeclared.pov error" "objects/iso.pov missing feature" "bad/hang.pov hang" "bad/crash.pov crash"; do
  expect "$tsv" "${want%% *}" outcome "${want#* }"
done
expect "$tsv" objects/iso.pov detail ovus
expect "$tsv" objects/iso.pov where iso.pov:5
expect "$tsv" bad/undeclared.pov detail "undeclared identifier 'Undeclared'"
expect "$tsv" bad/crash.pov detail "check: killed by SIGSEGV"
expect "$tsv" noref.pov detail "POV-Ray (exit status 1): File 'noref.pov' line 1: Parse Error: made up"
expect "$tsv" objects/sphere.pov bad_percent 0.00
[ -n "$(field "$tsv" objects/sphere.pov povray_s)" ] || fail "no POV-Ray time for objects/sphere.pov"
grep -q '^outcomes: match 1, close 1, differs 1, no reference 1, error 1, missing feature 1, hang 1, crash 1$' \
  "$work/first.out" || fail "summary: $(cat "$work/first.out")"
grep -qF '| `ovus` | 1 | objects/iso.pov |' "$work/out/first.md" || fail "no missing-feature table"
grep -qF '| `undeclared identifier '"'Undeclared'"'` | 1 | bad/undeclared.pov |' "$work/out/first.md" ||
  fail "no table of errors"
[ -s "$work/images/objects/sphere.diff.png" ] || fail "--images kept no difference image"
calls=$(grep -c +I "$work/povray.log")

# Again: every reference (and POV-Ray's failure) comes from the cache, with its time.
run second -o "$work/out/second.md"
(($(grep -c +I "$work/povray.log") == calls)) || fail "the second run rendered with POV-Ray again"
for s in objects/sphere.pov close.pov differs.pov noref.pov; do
  expect "$work/out/second.tsv" "$s" povray_cached yes
  expect "$work/out/second.tsv" "$s" povray_s "$(field "$tsv" "$s" povray_s)"
done

# A filter runs a subset and writes nothing unless told; --compare reports a change.
sed -i 's/^objects\/sphere\.pov\tmatch\t/objects\/sphere.pov\terror\tmade up/' "$tsv"
run filtered 'objects/*' --compare "$tsv"
grep -q '^\[[0-9]/2\]' "$work/filtered.err" || fail "the filter 'objects/*' did not pick 2 scenes"
grep -q 'written:' "$work/filtered.out" && fail "a filtered run without -o wrote files"
grep -qF 'objects/sphere.pov: error (made up) -> match' "$work/filtered.out" ||
  fail "--compare: $(cat "$work/filtered.out")"

((failures == 0)) && echo "sample-scenes: pass"
exit $((failures > 0))
