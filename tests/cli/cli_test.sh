#!/usr/bin/env bash
# End-to-end tests of the povc command: exit codes, --help, outputs, and that a failed run
# writes no image and clobbers none. Usage: cli_test.sh POVC CASE
set -u
povc=$1
case_name=$2
imgcompare=${3:-}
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

# A mirror box holding a mirror-glass sphere, at depth 256: the ray tree never ends in practice.
cat >runaway.pov <<'POV'
global_settings { max_trace_level 256 adc_bailout 0 }
camera { location <0,0,-1> look_at 0 }
light_source { <0,1,-1> color rgb 1 }
#declare M = finish { reflection 1 }
plane { x, 2 pigment { rgb 0 } finish { M } }
plane { x, -2 pigment { rgb 0 } finish { M } }
plane { y, 2 pigment { rgb 0 } finish { M } }
plane { y, -2 pigment { rgb 0 } finish { M } }
plane { z, 2 pigment { rgb 0 } finish { M } }
plane { z, -2 pigment { rgb 0 } finish { M } }
sphere { 0, 0.5 pigment { rgbf 1 } finish { reflection 1 } interior { ior 1.5 } }
POV
no_temporaries() {  # no_temporaries WHAT: fails if a hidden file (a temporary image) is left
  local left
  left=$(ls -A | grep '^\.' || true)
  [ -z "$left" ] || fail "$1 left temporary files: $left"
}
wait_for_temporary() {  # waits (up to 20 s) for the render to have opened its temporary image
  for _ in $(seq 200); do
    ls -A | grep -q '^\.run\.png\.' && return 0
    sleep 0.1
  done
  fail "no temporary image appeared"
}
wait_for_exit() {  # wait_for_exit PID: its exit status in $got, after at most 20 s (then killed)
  for _ in $(seq 200); do
    kill -0 "$1" 2>/dev/null || break
    sleep 0.1
  done
  if kill -0 "$1" 2>/dev/null; then
    kill -s KILL "$1"
    fail "process $1 did not end within 20 s of its signal"
  fi
  wait "$1"
  got=$?
}
# A shell starts a background command with SIGINT and SIGQUIT ignored, which povc keeps
# ignoring (as it keeps nohup's SIGHUP ignored): these start with every signal at its default.
background() { env --default-signal "$@" & }

case "$case_name" in
  dump_expanded)
    # The expanded scene renders to the same bytes in povc, and to POV-Ray's picture of the
    # original in POV-Ray; conformance/dir_rand_grid's loops, rand() and include make it.
    scene=$(dirname "$0")/../conformance/dir_rand_grid.pov
    ref=$(dirname "$0")/../conformance/ref/dir_rand_grid.png
    expect_status 0 "$povc" --dump-expanded --compat povray37 "$scene"
    cp out.txt expanded.pov
    grep -q '#' <(grep -v '^//\|^#version' expanded.pov) && fail "the expanded scene still has directives"
    expect_status 0 "$povc" --render --compat povray37 -W 200 -H 150 -q "$scene" -o original.png
    expect_status 0 "$povc" --render --compat povray37 -W 200 -H 150 -q expanded.pov -o expanded.png
    cmp -s original.png expanded.png || fail "the expanded scene renders differently in povc"
    if command -v povray >/dev/null; then
      povray +Iexpanded.pov +Opovray.png +W200 +H150 -D -A -GA File_Gamma=1.0 >/dev/null 2>&1 ||
        fail "POV-Ray does not render the expanded scene"
      "$imgcompare" povray.png "$ref" >cmp.txt || fail "POV-Ray's render of it differs: $(cat cmp.txt)"
    fi
    ;;
  file_io)
    # #write beside the output image, #read it back; reading or writing elsewhere is refused
    # unless --allow-io names the folder.
    mkdir -p scene out other
    cat >scene/io.pov <<'POV'
#version 3.7;
#fopen Out "data.txt" write
#write (Out, "\"label\", ", 2.5, ", ", <1, 2, 3>, "\n")
#fclose Out
#fopen In "../out/data.txt" read
#read (In, Label, Value, Vector)
#fclose In
#debug concat(Label, " ", str(Value, 0, 1), " ", vstr(3, Vector, ",", 0, 0), "\n")
POV
    expect_status 1 "$povc" --check scene/io.pov -o out/io.png
    expect_stderr "povc does not let a scene read"
    expect_status 0 "$povc" --check scene/io.pov -o out/io.png --allow-io out
    expect_stderr "label 2.5 1,2,3"
    [ -f out/data.txt ] || fail "#write wrote no out/data.txt"
    cat >scene/escape.pov <<'POV'
#version 3.7;
#fopen Out "../other/escaped.txt" write
POV
    expect_status 1 "$povc" --check scene/escape.pov -o out/x.png
    expect_stderr "povc does not let a scene write"
    [ -e other/escaped.txt ] && fail "a write outside the output folder was not refused"
    cat >scene/clobber.pov <<'POV'
#version 3.7;
#fopen Out "clobber.pov" write
POV
    expect_status 1 "$povc" --check scene/clobber.pov -o scene/x.png
    expect_stderr "is a file this scene reads"
    grep -q fopen scene/clobber.pov || fail "the scene file was overwritten"
    ;;
  help)
    expect_status 0 "$povc" --help
    for opt in --render --dump-ast --dump-ir --dump-expanded --json --output --width --height --max-depth \
      --min-weight --threads --bind-threads --compat --bit-depth --stats --quiet --werror --library-path --allow-io; do
      grep -qF -- "$opt" out.txt || fail "--help does not document $opt"
    done
    grep -qF "Exit status" out.txt || fail "--help does not state the exit statuses"
    grep -qF "128 + its number" out.txt || fail "--help does not state the status after a signal"
    grep -qF "standard input" out.txt || fail "--help does not say that - is the standard input"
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
    # A long sum is not deep: 200,000 terms are read in a loop.
    python3 -c "print('#declare X = ' + '+'.join(['1'] * 200000) + ';')" >chain.pov
    expect_status 0 "$povc" --check chain.pov
    printf '/* /* nested */ still open\n' >comment.pov
    expect_status 1 "$povc" comment.pov
    expect_stderr "unterminated comment"
    # An undeclared name of 10 MB: named in a few hundred bytes, not echoed whole.
    python3 -c "print('#declare X = ' + 'a' * 10000000 + ';')" >longname.pov
    expect_status 1 "$povc" --check longname.pov
    expect_stderr "undeclared identifier 'aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa...aaaaaaaaaaaaaaa' (10000002 bytes)"
    [ "$(wc -c <err.txt)" -lt 2000 ] || fail "a 10 MB name took $(wc -c <err.txt) bytes of messages"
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
  stdin_and_special_files)
    # '-' is the standard input, named <stdin> in messages; its image is stdin.png by default.
    "$povc" - -W 8 -H 8 -q <good.pov >out.txt 2>err.txt || fail "'povc -' exited $?: $(head -c 300 err.txt)"
    [ -s stdin.png ] || fail "'povc -' wrote no stdin.png"
    printf 'spher { 0, 1 }\n' | "$povc" - --check >out.txt 2>err.txt
    [ $? -eq 1 ] || fail "'povc -' of a bad scene did not exit 1"
    expect_stderr "<stdin>:1:1: error: unknown keyword 'spher'"
    # A pipe (by its /dev/fd name) and a file under /proc (which says it holds 0 bytes) are read
    # to their end: /proc/self/status is no scene, and its text is read (a file read as empty
    # would be a scene with no error).
    expect_status 0 "$povc" <(cat good.pov) -W 8 -H 8 -o pipe.png -q
    [ -s pipe.png ] || fail "a scene read from a pipe rendered no image"
    expect_status 1 "$povc" --check /proc/self/status
    grep -qE '^/proc/self/status:[0-9]+:[0-9]+: error: ' err.txt ||
      fail "/proc/self/status read as no scene without an error: $(head -c 600 err.txt)"
    ;;
  extreme_values)
    # Values at the edge of what a double holds reach the tracer: each renders, and leaves no
    # temporary file (each once crashed, leaving a 0-byte one).
    # An ior from about 1.35e154 (eta^2 overflows): a NaN ray made the BVH walk overflow its stack.
    printf 'camera { location <0,0,-3> look_at 0 }\nlight_source { <3,5,-6> color rgb 1 }\n%s\n' \
      'sphere { 0, 1 pigment { color rgbf 1 } interior { ior 1e200 } }' >ior.pov
    expect_status 0 "$povc" ior.pov -W 33 -H 33 -o ior.png -q
    # max_trace_level 100000 between two mirrors: the recursion overflowed the stack.
    cat >mirrors.pov <<'POV'
global_settings { max_trace_level 100000 adc_bailout 0 }
camera { location <0,0,-3> look_at 0 }
light_source { <0,0,-2> color rgb 1 }
plane { z, 1 pigment { rgb 0 } finish { reflection 1 ambient 0 diffuse 0 } }
plane { z, -5 pigment { rgb 0 } finish { reflection 1 ambient 0 diffuse 0 } }
POV
    expect_status 0 "$povc" mirrors.pov -W 16 -H 16 -o mirrors.png -q
    # 20,000 nested glass spheres of ior 1: straight-through rays keep their generation, and the
    # 40,000 of them one inside the other overflowed the stack whatever the depth.
    awk 'BEGIN { print "global_settings { adc_bailout 0 }"; print "camera { location <0,0,-100> look_at 0 }"
                 for (i = 1; i <= 20000; ++i) printf "sphere { 0, %g pigment { rgbf 1 } }\n", i * 0.004 }' >onion.pov
    expect_status 0 "$povc" onion.pov -W 8 -H 8 -o onion.png -q
    for f in ior mirrors onion; do [ -s $f.png ] || fail "$f.pov rendered no image"; done
    # A camera at 1e308: look_at - location would overflow. An error at the location, and nothing
    # rendered (it once rendered garbage, told only that it looked along its sky).
    printf 'camera { location <0,0,1e308> look_at 0 }\nsphere { 0, 1 pigment { rgb 1 } }\n' >far.pov
    expect_status 1 "$povc" far.pov -W 8 -H 8 -o far.png
    expect_stderr "far.pov:1:10: error: this camera vector has a component of 1e+308"
    [ ! -e far.png ] || fail "a camera without a direction rendered an image"
    leftovers=$(ls -A | grep '^\.' || true)
    [ -z "$leftovers" ] || fail "temporary files left: $leftovers"
    ;;
  signals)
    # A signal mid-render: one line, no temporary image and no image left, and the process ends
    # by the signal, so the shell sees 128 + its number.
    for sig in INT TERM HUP QUIT; do
      background "$povc" runaway.pov -W 64 -H 64 -o run.png >out.txt 2>err.txt
      pid=$!
      wait_for_temporary
      kill -s $sig $pid
      wait_for_exit $pid
      want=$((128 + $(kill -l $sig)))
      [ "$got" -eq "$want" ] || fail "SIG$sig mid-render: exit $got, expected $want; stderr: $(head -c 300 err.txt)"
      expect_stderr "povc: interrupted by SIG$sig after"
      [ "$(grep -c 'interrupted' err.txt)" -eq 1 ] || fail "SIG$sig: not one line: $(cat err.txt)"
      [ ! -e run.png ] || fail "SIG$sig left an image"
      no_temporaries "SIG$sig"
    done
    # --stats still reports what was traced; and a second SIGINT, at once, ends it all the same.
    background "$povc" runaway.pov -W 64 -H 64 -o run.png --stats >out.txt 2>err.txt
    pid=$!
    wait_for_temporary
    kill -s INT $pid
    kill -s INT $pid
    wait_for_exit $pid
    [ "$got" -eq 130 ] || fail "two SIGINTs: exit $got, expected 130"
    expect_stderr "interrupted by SIGINT"
    no_temporaries "two SIGINTs"
    # Outside the render (here: waiting for the scene on the standard input) it ends at once.
    mkfifo scene_pipe
    background "$povc" scene_pipe -o stdin.png >out.txt 2>err.txt
    pid=$!
    exec 3>scene_pipe  # povc now waits for the scene's first byte
    sleep 0.5
    kill -s TERM $pid
    wait_for_exit $pid
    exec 3>&-
    [ "$got" -eq 143 ] || fail "SIGTERM while reading: exit $got, expected 143"
    expect_stderr "povc: interrupted by SIGTERM: no image written"
    # --check writes no image, and does not say it wrote none.
    background "$povc" --check scene_pipe >out.txt 2>err.txt
    pid=$!
    exec 3>scene_pipe
    sleep 0.5
    kill -s INT $pid
    wait_for_exit $pid
    exec 3>&-
    [ "$got" -eq 130 ] || fail "SIGINT during --check: exit $got, expected 130"
    [ "$(cat err.txt)" = "povc: interrupted by SIGINT" ] || fail "SIGINT during --check: $(cat err.txt)"
    # Past a soft CPU-time limit, SIGXCPU ends it the same way (a hard limit's SIGKILL cannot be
    # caught).
    (ulimit -S -t 2 && exec "$povc" runaway.pov -W 64 -H 64 -o run.png >out.txt 2>err.txt) &
    wait_for_exit $!
    [ "$got" -eq 152 ] || fail "past the CPU-time limit: exit $got, expected 152"
    expect_stderr "povc: interrupted by SIGXCPU"
    no_temporaries "SIGXCPU"
    # A crash's signal (here sent, as a crash would raise it) ends povc as it would have, but
    # without the temporary image. (Under AddressSanitizer a SIGSEGV is its report's, status 1.)
    crash_signals="SEGV ABRT"
    ldd "$povc" | grep -q libasan && crash_signals=ABRT
    for sig in $crash_signals; do
      background "$povc" runaway.pov -W 64 -H 64 -o run.png >out.txt 2>err.txt
      pid=$!
      wait_for_temporary
      kill -s $sig $pid
      wait_for_exit $pid
      want=$((128 + $(kill -l $sig)))
      [ "$got" -eq "$want" ] || fail "SIG$sig: exit $got, expected $want"
      no_temporaries "SIG$sig"
    done
    # A signal ignored on entry stays ignored (nohup): the render goes on, and ends by another.
    (trap '' HUP && exec "$povc" runaway.pov -W 64 -H 64 -o run.png >out.txt 2>err.txt) &
    pid=$!
    wait_for_temporary
    kill -s HUP $pid
    sleep 0.5
    kill -0 $pid 2>/dev/null || fail "an ignored SIGHUP ended the render"
    kill -s TERM $pid
    wait_for_exit $pid
    [ "$got" -eq 143 ] || fail "SIGTERM after an ignored SIGHUP: exit $got, expected 143"
    no_temporaries "an ignored SIGHUP"
    ;;
  output_rules)
    # The scene is never the output, under its own name or another: not by -o, not by default.
    cp good.pov scene.pov
    expect_status 3 "$povc" scene.pov -o scene.pov -W 8 -H 8 -q
    expect_stderr "'scene.pov' is read by the scene: the image must not replace it"
    ln scene.pov hard.png
    ln -s scene.pov soft.png
    expect_status 3 "$povc" scene.pov -o hard.png -W 8 -H 8 -q
    expect_status 3 "$povc" scene.pov -o soft.png -W 8 -H 8 -q
    expect_stderr "the same file as 'scene.pov'"
    cp good.pov named.png
    expect_status 3 "$povc" named.png -W 8 -H 8 -q  # its default output is named.png
    cmp -s scene.pov good.pov && cmp -s named.png good.pov || fail "a scene file was replaced"
    # Nor a file that is not regular (a named pipe here; a device alike).
    mkfifo fifo.png
    expect_status 3 "$povc" good.pov -o fifo.png -W 8 -H 8 -q
    expect_stderr "'fifo.png' is a named pipe"
    [ -p fifo.png ] || fail "the named pipe was replaced"
    # A symbolic link is written through to its target; the link stays.
    printf 'old' >target.png
    ln -s target.png link.png
    expect_status 0 "$povc" good.pov -o link.png -W 8 -H 8 -q
    [ -L link.png ] || fail "the symbolic link was replaced"
    [ "$(head -c 4 target.png | tail -c 3)" = "PNG" ] || fail "the link's target is not the new image"
    no_temporaries "the output rules"
    ;;
  full_disk)
    # A write that fails (here past a file-size limit; a full disk alike) names the file and the
    # cause, leaves nothing behind, and keeps an image that was there.
    printf 'precious' >big.png
    (ulimit -f 8 && exec "$povc" good.pov -W 256 -H 256 -o big.png) >out.txt 2>err.txt
    got=$?
    [ "$got" -eq 3 ] || fail "past the file-size limit: exit $got, expected 3; stderr: $(head -c 300 err.txt)"
    expect_stderr "povc: error: cannot write 'big.png': File too large"
    [ "$(cat big.png)" = "precious" ] || fail "a failed write clobbered big.png"
    no_temporaries "a failed write"
    ;;
  out_of_memory)
    # 60,000 spheres (4 MB) need some 100 MB to render; under an address-space limit every stage
    # that runs short gets a message and status 4, never an abort, and no image is left behind.
    awk 'BEGIN { print "camera { location <0, 0, -30> look_at 0 }"
                 print "light_source { <10, 10, -10> color rgb 1 }"
                 for (i = 0; i < 60000; ++i)
                   printf "sphere { <%.3f, %.3f, %.3f>, 0.1 pigment { rgb <0.5, 0.2, 0.9> } }\n",
                          (i % 40) - 20, (int(i / 40) % 40) - 20, int(i / 1600) }' >many.pov
    # --check needs some 26 MB on one thread (a limit this low leaves room for no other thread),
    # so it runs short under 20 MB.
    for mode in "40000 --render -W 64 -H 64 -o many.png" "20000 --check" "40000 --dump-ast" \
      "40000 --render --threads 8 -W 64 -H 64 -o many.png"; do
      limit=${mode%% *}
      mode=${mode#* }
      # shellcheck disable=SC2086
      (ulimit -v $limit && exec "$povc" $mode many.pov) >out.txt 2>err.txt
      got=$?
      [ "$got" -eq 4 ] || fail "'$mode' under $limit KB exited $got, expected 4; stderr: $(head -c 300 err.txt)"
      expect_stderr "povc: error: out of memory"
      [ ! -e many.png ] || fail "'$mode' under $limit KB left an image"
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
    # 1,024 threads asked for under 100 MB: as many start as have room for their stacks, and the
    # render runs on those (it once started as many as fit, then ran out of memory).
    rm -f good.png
    (ulimit -v 100000 && exec "$povc" --render --threads 1024 -W 64 -H 64 -o good.png good.pov) >out.txt 2>err.txt
    got=$?
    [ "$got" -eq 0 ] || fail "1,024 threads under 100 MB: exit $got, expected 0; stderr: $(head -c 300 err.txt)"
    [ -s good.png ] || fail "1,024 threads under 100 MB: no image"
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
  pov_switches)
    # POV-Ray's switches beside povc's options: +I +O +W +H, -D, +L, +FN16, +WT; +J and +Q warn.
    expect_status 0 "$povc" +Igood.pov +Opov.png +W40 +H30 -D -q
    [ "$(png_size pov.png)" = 40x30 ] || fail "+W40 +H30 gave $(png_size pov.png)"
    expect_status 0 "$povc" good.pov +w24 +h16 +WT1 -o lower.png +FN16
    [ "$(png_size lower.png)" = 24x16 ] || fail "+w24 +h16 gave $(png_size lower.png)"
    [ "$(od -An -tu1 -j24 -N1 lower.png | tr -d ' ')" = 16 ] || fail "+FN16 did not write 16 bits"
    expect_status 0 "$povc" +Igood.pov +Oq.png +W8 +H8 +Q9 +J
    expect_stderr "'+Q9' is ignored: povc renders at full quality"
    expect_stderr "povc does not jitter antialiasing samples"
    expect_status 2 "$povc" +Igood.pov +Oq.png +W8 +H8 +J --werror
    mkdir -p lib
    echo '#declare Lib_Colour = rgb <0, 1, 0>;' >lib/mine.inc
    printf '#include "mine.inc"\nsphere { 0, 1 pigment { Lib_Colour } }\n' >uses_lib.pov
    expect_status 0 "$povc" uses_lib.pov +W8 +H8 -q +L"$work/lib"
    # A switch after povc's own option wins; -A after +A turns antialiasing off again.
    expect_status 0 "$povc" good.pov -W 10 +W12 -H 10 -q +A0.3 -A
    [ "$(png_size good.png)" = 12x10 ] || fail "+W12 after -W 10 gave $(png_size good.png)"
    # Unknown or bad switches: a clear error, status 2, no image.
    expect_status 2 "$povc" +Igood.pov +Z3 +Onone.png
    expect_stderr "unknown POV-Ray switch '+Z3'; povc reads +I +O +W +H"
    [ -e none.png ] && fail "an unknown switch wrote an image"
    expect_status 2 "$povc" +Igood.pov +Wabc
    expect_stderr "'+Wabc' needs a whole number from 1 to 65535"
    expect_status 2 "$povc" +Igood.pov +R12
    expect_stderr "'+R12' needs a whole number from 1 to 9"
    expect_status 2 "$povc" +Igood.pov +A-1
    expect_stderr "'+A-1': the threshold is a number from 0 up"
    expect_status 2 "$povc" +I
    expect_stderr "'+I' needs a file name"
    expect_status 2 "$povc" good.pov +Ibad.pov
    expect_stderr "two scenes given"
    expect_status 2 "$povc" +W10
    expect_stderr "scene"
    expect_status 2 "$povc" +Igood.pov +FT
    expect_stderr "povc writes PNG"
    expect_status 0 "$povc" --help
    grep -qF "POV-Ray's switches are read too" out.txt || fail "--help does not name POV-Ray's switches"
    ;;
  ini_files)
    # POV-Ray INI files: povc scene.ini or +Iscene.ini; keys in any case, ';' comments, switches
    # on their own lines, [sections] passed over, unknown keys warn, bad values fail.
    cat >run.ini <<'INI'
; an INI file as POV-Ray reads it
Input_File_Name=good.pov
output_file_name = "ini.png"
Width=40
HEIGHT=30   ; comment
Antialias=on
Antialias_Threshold=0.3
Antialias_Depth=2
Jitter=off
Library_Path=lib
Display=off
+WT1
Fancy_Key=3
[Other]
Width=10
INI
    mkdir -p lib
    expect_status 0 "$povc" run.ini
    [ "$(png_size ini.png)" = 40x30 ] || fail "run.ini gave $(png_size ini.png)"
    expect_stderr "run.ini:13: povc does not read the INI key 'Fancy_Key': left out"
    # A switch after the INI wins; +Iname.ini reads it too.
    expect_status 0 "$povc" +Irun.ini +W20 -q
    [ "$(png_size ini.png)" = 20x30 ] || fail "+Irun.ini +W20 gave $(png_size ini.png)"
    # The INI's antialiasing equals the switches'.
    expect_status 0 "$povc" good.pov -o sw.png +W40 +H30 +A0.3 +R2 -J -q
    expect_status 0 "$povc" run.ini -q
    cmp -s sw.png ini.png || fail "the INI's antialiasing differs from +A0.3 +R2"
    printf 'Width=abc\n' >bad.ini
    expect_status 2 "$povc" bad.ini
    expect_stderr "bad.ini:1: '+Wabc' needs a whole number from 1 to 65535"
    expect_status 2 "$povc" +Inone.ini
    expect_stderr "cannot open the INI file 'none.ini'"
    printf 'Antialias=maybe\nInput_File_Name=good.pov\n' >bool.ini
    expect_status 2 "$povc" bool.ini
    expect_stderr "bool.ini:1: Antialias needs on or off, not 'maybe'"
    printf 'Input_File_Name=self.ini\n' >self.ini
    expect_status 2 "$povc" self.ini
    expect_stderr "INI files nest more than 8 deep"
    ;;
  antialias)
    # +A0.3 -J (method 1, depth 3) against POV-Ray's own render with the same switches
    # (antialias/make-reference.sh); without antialiasing the picture must fail the same bounds.
    dir=$(dirname "$0")/antialias
    [ -f "$dir/ref/aa_edges.png" ] || fail "no reference $dir/ref/aa_edges.png"
    expect_status 0 "$povc" "$dir/aa_edges.pov" -o aa.png +W160 +H120 --compat povray37 -q +A0.3 -J
    "$imgcompare" aa.png "$dir/ref/aa_edges.png" --max-bad-fraction 0.005 --max-mean 0.1 --tolerance 2 \
      >cmp.txt || fail "+A0.3 differs from POV-Ray's: $(cat cmp.txt)"
    echo "antialias +A0.3 -J: $(cat cmp.txt)"
    expect_status 0 "$povc" "$dir/aa_edges.pov" -o plain.png +W160 +H120 --compat povray37 -q
    "$imgcompare" plain.png "$dir/ref/aa_edges.png" --max-bad-fraction 0.005 --max-mean 0.1 --tolerance 2 \
      >cmp.txt && fail "the render without antialiasing passes too: the test cannot fail"
    # povc's own option gives the same bytes; the thread count changes none.
    expect_status 0 "$povc" "$dir/aa_edges.pov" -o own.png -W 160 -H 120 --compat povray37 -q \
      --antialias 0.3 --aa-depth 3 -t 1
    cmp -s aa.png own.png || fail "--antialias 0.3 -t 1 differs from +A0.3"
    expect_status 0 "$povc" "$dir/aa_edges.pov" -o t3.png -W 150 -H 100 -q --antialias 0.1 +R4 -t 3
    expect_status 0 "$povc" "$dir/aa_edges.pov" -o t1.png -W 150 -H 100 -q --antialias 0.1 +R4 -t 1
    cmp -s t1.png t3.png || fail "antialiasing on 3 threads differs from 1"
    expect_status 2 "$povc" "$dir/aa_edges.pov" --antialias -1
    ;;
  *)
    echo "unknown case $case_name"
    exit 2
    ;;
esac
[ "$failures" -eq 0 ] && echo "cli/$case_name: ok"
exit $((failures > 0))
