#!/usr/bin/env bash
# The expression cache changes nothing: every scene of the tests, of scenes/ and (when installed)
# POV-Ray's sample scenes gives the same IR, the same diagnostics and the same exit status with
# the cache (loops and macros replaying their expressions) as without it (every expression read
# from its tokens). Usage: expression_cache_test.sh POVC SOURCE_DIR [EVERY]: with EVERY, only
# every EVERY-th of the found scenes (for the sanitizer build, ten times slower).
set -u
povc=$1
source_dir=$2
every=${3:-1}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
count=0

# Scenes made for the cache: a name changing its kind between two readings, warnings and errors
# that come only on some iterations, and everything a replay repeats.
cat >"$work/kinds.pov" <<'POV'
#declare S = seed(7);
#macro M(V) #local Q = V * 2 + <1, 2, 3>.y; sphere { Q, 1 } #end
#for (I, 0, 5)
  #if (I = 3) #declare A = <1, 2, 3>; #else #declare A = I; #end
  #declare B = -A / 2 + rand(S) - !I + (I < 2 & I > 0 | I = 5);
  #declare D = 1 / (I - 2);
  M(A)
  sphere { B, 1 pigment { rgb <I / 5, rand(S), 0.5>.gray + <0, 0.1, 0> transmit I / 10 } }
  #declare C = acos(1 - I / 2);
  sphere { -C, 1 }
#end
POV
cat >"$work/strings.pov" <<'POV'
#declare N = 0;
#while (N < 4)
  #if (N = 2) #declare X = "two"; #else #declare X = N * 1.5; #end
  #declare Y = (N = 2 ? 0 : X);
  #debug concat(str(N, 0, 1), "\n")
  #declare N = N + 1;
#end
sphere { 0, Y }
POV

compare() {  # compare SCENE
  local scene=$1 dir
  dir=$(dirname "$scene")
  count=$((count + 1))
  (cd "$dir" && timeout 60 "$povc" --dump-ir "$scene" >"$work/a.out" 2>"$work/a.err"; echo $? >"$work/a.status")
  (cd "$dir" && timeout 60 "$povc" --dump-ir --no-expression-cache "$scene" >"$work/b.out" 2>"$work/b.err"; echo $? >"$work/b.status")
  if ! cmp -s "$work/a.status" "$work/b.status" || ! cmp -s "$work/a.out" "$work/b.out" || ! cmp -s "$work/a.err" "$work/b.err"; then
    echo "FAIL: $scene differs with the expression cache:"
    diff <(cat "$work/a.status" "$work/a.out" "$work/a.err") <(cat "$work/b.status" "$work/b.out" "$work/b.err") | head -20
    failures=$((failures + 1))
  fi
}

compare "$work/kinds.pov"
compare "$work/strings.pov"
# They replay (else the comparison proves little): each expression of their loops is recorded
# at the first iteration and replayed after, except where a name changed its kind (read again
# that once) and where it warned (read again every time).
for scene in kinds strings; do
  "$povc" --check --stats "$work/$scene.pov" 2>"$work/stats.err" >/dev/null
  grep -qE "[1-9][0-9]* expressions replayed" "$work/stats.err" || { echo "FAIL: $scene.pov replays nothing: $(tail -1 "$work/stats.err")"; failures=$((failures + 1)); }
done
found=0
while IFS= read -r -d '' scene; do
  found=$((found + 1))
  [ $(((found - 1) % every)) -eq 0 ] && compare "$scene"
done < <(find "$source_dir/tests" "$source_dir/scenes" /usr/share/doc/povray/examples -name '*.pov' -print0 2>/dev/null | sort -z)
echo "$count scenes compared, $failures differ"
[ "$failures" -eq 0 ]
