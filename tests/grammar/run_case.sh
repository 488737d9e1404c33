#!/usr/bin/env bash
# One grammar case: runs `povc --dump-ast` on cases/NAME.pov from inside cases/ (so positions
# print as NAME.pov:line:col) and compares with the expected files beside it:
#   NAME.ast   expected stdout of --dump-ast (exit status 0)
#   NAME.json  expected stdout of --dump-ast --json (exit status 0)
#   NAME.err   expected stderr (exit status 1 when there is no .ast/.json, else 0)
# Without NAME.err, stderr must be empty.
set -u
povc=$1
name=$2
cd "$(dirname "$0")/cases" || exit 2
status=0
actual_out=$(mktemp) actual_err=$(mktemp)
trap 'rm -f "$actual_out" "$actual_err"' EXIT

check() {  # check EXPECTED ACTUAL WHAT
  if ! diff -u --label "expected $3" --label "actual $3" "$1" "$2"; then status=1; fi
}

run() {  # run EXPECTED_STATUS ARGS...
  local want=$1
  shift
  "$povc" "$@" "$name.pov" >"$actual_out" 2>"$actual_err"
  local got=$?
  if [ "$got" -ne "$want" ]; then
    echo "exit status $got, expected $want"
    status=1
  fi
}

if [ -f "$name.ast" ] || [ -f "$name.json" ]; then
  if [ -f "$name.ast" ]; then
    run 0 --dump-ast
    check "$name.ast" "$actual_out" "--dump-ast"
    if [ -f "$name.err" ]; then check "$name.err" "$actual_err" stderr; else check /dev/null "$actual_err" stderr; fi
  fi
  if [ -f "$name.json" ]; then
    run 0 --dump-ast --json
    check "$name.json" "$actual_out" "--dump-ast --json"
  fi
elif [ -f "$name.err" ]; then
  run 1 --dump-ast
  check "$name.err" "$actual_err" stderr
  check /dev/null "$actual_out" stdout
else
  echo "case $name has no .ast, .json or .err file"
  status=1
fi
exit $status
