#!/usr/bin/env bash
# The hostile suite can fail: run against a stand-in for povc that misbehaves in one way at a
# time, mutate.py and resources.py must fail each time, and pass a stand-in that behaves.
# Usage: harness_test.sh MUTATE_PY (resources.py beside it)
set -u
mutate=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
printf 'sphere { 0, 1 }\n' >"$work/one.pov"
# The stand-in: what it does is $FAKE; it is run in the mutant's folder, the scene's name last
# but for --render's options.
cat >"$work/fake_povc" <<'SH'
#!/bin/bash
case "$FAKE" in
  fine) exit 1 ;;                                   # a scene error, reported with no position
  crash) kill -s SEGV $$ ;;
  status) exit 4 ;;
  hang) trap '' INT; sleep 30 ;;
  position) echo "m.pov:99:1: error: far past the end" >&2; exit 1 ;;
  column) echo "m.pov:1:500: error: far past the line's end" >&2; exit 1 ;;
  leftover) : >.m.png.XXXXXX; exit 1 ;;
  noimage) exit 0 ;;
esac
SH
chmod +x "$work/fake_povc"
for fake in fine crash status hang position column leftover noimage; do
  FAKE=$fake python3 "$mutate" "$work/fake_povc" "$work/one.pov" --mutants 2 --timeout 1 --grace 1 --out "$work/out_$fake" \
    >"$work/log" 2>&1
  got=$?
  want=1
  [ "$fake" = fine ] && want=0
  if [ "$got" -ne "$want" ]; then
    echo "FAIL: a stand-in that does '$fake': the harness exited $got, expected $want"
    cat "$work/log"
    failures=$((failures + 1))
  elif [ "$want" -eq 1 ] && ! grep -q '^FAIL .*one_' "$work/log"; then
    echo "FAIL: a stand-in that does '$fake': the harness failed without naming a mutant"
    cat "$work/log"
    failures=$((failures + 1))
  fi
done
# resources.py alike, with the same stand-in.
for fake in fine crash leftover; do
  FAKE=$fake python3 "$(dirname "$mutate")/resources.py" "$work/fake_povc" "$work/one.pov" >"$work/log" 2>&1
  got=$?
  want=1
  [ "$fake" = fine ] && want=0
  if [ "$got" -ne "$want" ] || { [ "$want" -eq 1 ] && ! grep -q '^FAIL one.pov' "$work/log"; }; then
    echo "FAIL: resources.py with a stand-in that does '$fake': exit $got, expected $want"
    cat "$work/log"
    failures=$((failures + 1))
  fi
done
[ "$failures" -eq 0 ] && echo "hostile/harness: ok"
exit $((failures > 0))
