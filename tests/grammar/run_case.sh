#!/usr/bin/env bash
# One grammar case: runs povc on cases/NAME.pov from inside cases/ (so positions print as
# NAME.pov:line:col) and compares with the expected files beside it:
#   NAME.ast   expected stdout of --dump-ast (exit status 0): the syntax tree the grammar builds
#   NAME.json  expected stdout of --dump-ast --json (exit status 0)
#   NAME.ir    expected stdout of --dump-ir (exit status 0): what the interpreter made of it
#   NAME.err   expected stderr of --check, with exit status 1: the scene's errors
#   NAME.warn  expected stderr of --check, with exit status 0: the scene's warnings
# Without NAME.err or NAME.warn, stderr must be empty.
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
    echo "$* exited with status $got, expected $want"
    status=1
  fi
}

found=0
if [ -f "$name.ast" ]; then
  found=1
  run 0 --dump-ast
  check "$name.ast" "$actual_out" "--dump-ast"
  check /dev/null "$actual_err" "--dump-ast stderr"
fi
if [ -f "$name.json" ]; then
  found=1
  run 0 --dump-ast --json
  check "$name.json" "$actual_out" "--dump-ast --json"
fi
if [ -f "$name.ir" ]; then
  found=1
  run 0 --dump-ir
  check "$name.ir" "$actual_out" "--dump-ir"
  if [ -f "$name.warn" ]; then check "$name.warn" "$actual_err" stderr; else check /dev/null "$actual_err" stderr; fi
fi
if [ -f "$name.err" ]; then
  found=1
  run 1 --check
  check "$name.err" "$actual_err" stderr
  check /dev/null "$actual_out" stdout
fi
if [ -f "$name.warn" ] && [ ! -f "$name.ir" ]; then
  found=1
  run 0 --check
  check "$name.warn" "$actual_err" stderr
fi
if [ "$found" -eq 0 ]; then
  echo "case $name has no .ast, .json, .ir, .err or .warn file"
  status=1
fi
exit $status
