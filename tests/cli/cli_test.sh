#!/usr/bin/env bash
# End-to-end tests of the povc command: exit codes, --help, outputs, and that a failed run
# writes no image and clobbers none. Usage: cli_test.sh POVC CASE
set -u
povc=$1
case_name=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 2
failures=0

fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
expect_status() {  # expect_status WANT CMD...
  local want=$1
  shift
  "$@" >out.txt 2>err.txt
  local got=$?
  [ "$got" -eq "$want" ] || fail "'$*' exited $got, expected $want; stderr: $(head -c 600 err.txt)"
}
expect_stderr() {  # expect_stderr TEXT
  grep -qF -- "$1" err.txt || fail "stderr lacks '$1'; stderr: $(head -c 600 err.txt)"
}
expect_stderr_line() {  # expect_stderr_line LINE: a whole line of stderr
  grep -qxF -- "$1" err.txt || fail "stderr lacks the line '$1'; stderr: $(head -c 600 err.txt)"
}
png_size() {  # prints WIDTHxHEIGHT of a PNG from its IHDR
  od -An -tu1 -j16 -N8 "$1" | awk '{printf "%dx%d", $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8}'
}

cat >good.pov <<'POV'
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -3> look_at <0, 0, 0> }
light_source { <3, 5, -6> color rgb <1, 1, 1> }
sphere { <0, 0, 0>, 1 pigment { color rgb <1, 0, 0> } }
POV
cat >bad.pov <<'POV'
sphere { <0, 0, 0>, 1
  finsh { phong 0.5 }
}
POV
cat >semantic.pov <<'POV'
sphere { <0, 0, 0>, Radius pigment { color Undeclared } }
POV

case "$case_name" in
  help)
    expect_status 0 "$povc" --help
    for opt in --render --dump-ast --dump-ir --json --output --width --height --max-depth --min-weight \
      --threads --bind-threads --compat --bit-depth --stats --quiet --werror; do
      grep -qF -- "$opt" out.txt || fail "--help does not document $opt"
    done
    grep -qF "Exit status" out.txt || fail "--help does not state the exit statuses"
    ;;
  usage_errors)
    expect_status 2 "$povc"
    expect_status 2 "$povc" good.pov --width 0
    expect_status 2 "$povc" good.pov --height -5
    expect_status 2 "$povc" good.pov --width abc
    expect_status 2 "$povc" good.pov --max-depth -1
    expect_status 2 "$povc" good.pov --max-depth 0
    expect_status 2 "$povc" good.pov --min-weight 1.5
    expect_status 2 "$povc" good.pov --min-weight -0.1
    expect_status 2 "$povc" good.pov --compat povray36
    expect_status 2 "$povc" good.pov --bit-depth 12
    expect_status 2 "$povc" good.pov --no-such-option
    expect_stderr "--help"
    expect_status 2 "$povc" good.pov --render --dump-ast
    [ ! -e good.png ] || fail "a usage error wrote an image"
    ;;
  render_default_output)
    expect_status 0 "$povc" good.pov --width 64 --height 48 --quiet
    [ -f good.png ] || fail "no good.png written in the current folder"
    [ "$(png_size good.png)" = "64x48" ] || fail "good.png is $(png_size good.png), expected 64x48"
    [ "$(head -c 8 good.png | od -An -tx1 | tr -d ' ')" = "89504e470d0a1a0a" ] || fail "good.png is not a PNG"
    ;;
  render_scene_alone)
    expect_status 0 "$povc" good.pov -W 32 -H 32 -q
    [ -f good.png ] || fail "'povc SCENE' alone did not render"
    [ "$(png_size good.png)" = "32x32" ] || fail "size $(png_size good.png), expected 32x32"
    ;;
  render_default_size)
    expect_status 0 "$povc" --render good.pov -o big.png -q
    [ "$(png_size big.png)" = "512x512" ] || fail "default size is $(png_size big.png), expected 512x512"
    ;;
  render_ppm_and_16bit)
    expect_status 0 "$povc" good.pov -o out.ppm -W 20 -H 10 -q
    [ "$(head -c 2 out.ppm)" = "P6" ] || fail "out.ppm is not a binary PPM"
    [ "$(head -c 15 out.ppm | tr '\n' ' ')" = "P6 20 10 255 " ] || fail "PPM header: $(head -c 15 out.ppm | od -c)"
    expect_status 0 "$povc" good.pov -o deep.png -W 20 -H 10 --bit-depth 16 -q
    [ "$(od -An -tu1 -j24 -N1 deep.png | tr -d ' ')" = "16" ] || fail "deep.png is not 16 bits per channel"
    ;;
  scene_error_writes_nothing)
    expect_status 1 "$povc" bad.pov -o bad.png
    expect_stderr "bad.pov:2:3: error: unknown keyword 'finsh' in sphere"
    expect_stderr "did you mean 'finish'?"
    [ ! -e bad.png ] || fail "a failed run wrote bad.png"
    ls -A | grep -q '\.tmp' && fail "a temporary file was left: $(ls -A)"
    ;;
  semantic_errors_all_reported)
    expect_status 1 "$povc" semantic.pov -o semantic.png
    expect_stderr "Radius"
    expect_stderr "Undeclared"
    [ "$(grep -c 'error:' err.txt)" -ge 2 ] || fail "expected both undeclared names reported in one run"
    [ ! -e semantic.png ] || fail "a failed run wrote semantic.png"
    ;;
  no_clobber)
    printf 'precious' >keep.png
    expect_status 1 "$povc" bad.pov -o keep.png
    [ "$(cat keep.png)" = "precious" ] || fail "a failed run clobbered keep.png"
    mkdir ro && chmod 555 ro
    if [ "$(id -u)" -ne 0 ]; then
      expect_status 3 "$povc" good.pov -o ro/x.png -W 8 -H 8 -q
    fi
    expect_status 3 "$povc" good.pov -o no/such/dir/x.png -W 8 -H 8 -q
    expect_stderr "no/such/dir"
    ;;
  io_errors)
    expect_status 3 "$povc" missing.pov
    expect_stderr "missing.pov"
    mkdir adir
    expect_status 3 "$povc" adir
    expect_stderr "is a directory"
    ;;
  werror)
    printf 'camera { location 0 look_at z } camera { location 0 look_at z }\n' >warn.pov
    expect_status 0 "$povc" warn.pov -W 8 -H 8 -o w.png
    expect_stderr "warning:"
    expect_status 1 "$povc" warn.pov -W 8 -H 8 -o w2.png --werror
    expect_stderr "error:"
    [ ! -e w2.png ] || fail "--werror run wrote an image"
    ;;
  bad_inputs)
    : >empty.pov
    expect_status 0 "$povc" empty.pov -W 8 -H 8 -q
    printf '\x7fELF\x02\x01\x01\x00\x00\x00\x00\x00\xff\xfe' >garbage.pov
    expect_status 1 "$povc" garbage.pov
    expect_stderr "garbage.pov:1:1: error:"
    head -c 200000 /dev/zero | tr '\0' '{' >braces.pov
    expect_status 1 "$povc" braces.pov
    python3 -c "print('#declare X = ' + '(' * 200000 + '1' + ')' * 200000 + ';')" >parens.pov
    expect_status 1 "$povc" parens.pov
    expect_stderr "nesting is too deep"
    python3 -c "print('object { ' * 200000)" >objects.pov
    expect_status 1 "$povc" objects.pov
    expect_stderr "nesting is too deep"
    python3 -c "print('#declare X = ' + '+'.join(['1'] * 200000) + ';')" >chain.pov
    expect_status 1 "$povc" --dump-ast chain.pov
    expect_stderr "nested too deeply"
    printf '/* /* nested */ still open\n' >comment.pov
    expect_status 1 "$povc" comment.pov
    expect_stderr "unterminated comment"
    printf '#declare X = 1e999;\n' >huge.pov
    expect_status 1 "$povc" huge.pov
    expect_stderr "does not fit in a double"
    # 100 MB: a long comment, then a slip on its last line; reported at the right line, quickly.
    python3 -c "
import sys
line = '// ' + 'x' * 96 + '\n'
sys.stdout.write(line * 1048576)
sys.stdout.write('spher { 0, 1 }\n')" >hundred.pov
    expect_status 1 "$povc" hundred.pov
    expect_stderr "hundred.pov:1048577:1: error: unknown keyword 'spher' at top level"
    ;;
  out_of_memory)
    # 60,000 spheres (4 MB) need some 100 MB; under a 40 MB address-space limit every stage that
    # runs short gets a message and status 4, never an abort, and no image is left behind.
    awk 'BEGIN { print "camera { location <0, 0, -30> look_at 0 }"
                 print "light_source { <10, 10, -10> color rgb 1 }"
                 for (i = 0; i < 60000; ++i)
                   printf "sphere { <%.3f, %.3f, %.3f>, 0.1 pigment { rgb <0.5, 0.2, 0.9> } }\n",
                          (i % 40) - 20, (int(i / 40) % 40) - 20, int(i / 1600) }' >many.pov
    for mode in "--render -W 64 -H 64 -o many.png" "--check" "--dump-ast" "--render --threads 8 -W 64 -H 64 -o many.png"; do
      # shellcheck disable=SC2086
      (ulimit -v 40000 && exec "$povc" $mode many.pov) >out.txt 2>err.txt
      got=$?
      [ "$got" -eq 4 ] || fail "'$mode' under 40 MB exited $got, expected 4; stderr: $(head -c 300 err.txt)"
      expect_stderr "povc: error: out of memory"
      [ ! -e many.png ] || fail "'$mode' under 40 MB left an image"
    done
    # The same scene renders with the memory it needs.
    expect_status 0 "$povc" --render -W 64 -H 64 -o many.png many.pov
    # Under 20 MB a small scene still renders, on the threads that could be started (as few as
    # none: each thread's stack takes 8 MB of address space), where it once aborted.
    rm -f good.png
    (ulimit -v 20000 && exec "$povc" --render --threads 4 -W 64 -H 64 -o good.png good.pov) >out.txt 2>err.txt
    got=$?
    [ "$got" -eq 0 ] || fail "a render under 20 MB exited $got, expected 0; stderr: $(head -c 300 err.txt)"
    [ -s good.png ] || fail "a render under 20 MB left no image"
    ;;
  threads)
    # By default one thread per core of the process's affinity mask (what nproc counts too), so
    # that povc under taskset or in a cpuset uses the cores it was given and no more.
    expect_status 0 "$povc" good.pov -W 32 -H 32 -q --stats
    expect_stderr_line "povc stats: 32x32, $(nproc) thread$( (($(nproc) == 1)) || echo s)"
    expect_status 0 "$povc" good.pov -W 32 -H 32 -q --stats -t 3
    expect_stderr_line "povc stats: 32x32, 3 threads"
    expect_status 0 "$povc" good.pov -W 32 -H 32 -q --stats -t 2 --bind-threads
    expect_stderr_line "povc stats: 32x32, 2 threads, bound to cores"
    if command -v taskset >/dev/null; then
      # One core of those this test may use (it may run under taskset itself).
      core=$(sed -n 's/^Cpus_allowed_list:[[:space:]]*\([0-9]*\).*/\1/p' /proc/self/status)
      expect_status 0 taskset -c "$core" "$povc" good.pov -W 32 -H 32 -q --stats
      expect_stderr_line "povc stats: 32x32, 1 thread"
      expect_status 0 taskset -c "$core" "$povc" good.pov -W 32 -H 32 -q --stats --bind-threads
      expect_stderr_line "povc stats: 32x32, 1 thread, bound to cores"
      # The same picture whatever the threads and their binding.
      mv good.png one.png
      expect_status 0 "$povc" good.pov -W 32 -H 32 -q -t 2 --bind-threads
      cmp -s good.png one.png || fail "the 2-thread bound render differs from the 1-thread one"
    else
      echo "taskset is not installed: the affinity mask's part is left out"
    fi
    ;;
  *)
    echo "unknown case $case_name"
    exit 2
    ;;
esac
[ "$failures" -eq 0 ] && echo "cli/$case_name: ok"
exit $((failures > 0))
