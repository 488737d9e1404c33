#!/usr/bin/env bash
# povc's benchmark: povc against POV-Ray 3.7 on generated scenes.
#
#   bash bench/run.sh            # the full run (about 8 minutes on 2 free cores)
#   bash bench/run.sh --quick    # 1 repetition, quarter-size images (about a minute)
#
# What it does, in order:
#  1. builds povc and imgcompare (Release) in build/ (or BUILD_DIR), unless POVC and IMGCOMPARE
#     name binaries to use;
#  2. writes the scenes with bench/gen_scenes.py into a scratch folder under /tmp (nothing is
#     written into the repository except bench/results.md);
#  3. renders every scene with povc and with POV-Ray, alternately, REPS times each, both with
#     2 threads, each run timed by bench/measure.cpp (wall, CPU, peak memory, to the
#     microsecond), povc with --stats;
#  4. checks povc's image against POV-Ray's with imgcompare (the conformance bounds);
#  5. povc with 1 thread against 2 (unbound, and bound with --bind-threads), and two 1-thread
#     runs at once (the host's own scaling); the
#     three fields' time per ray, in runs of their own taken in turn; povc --check (parse +
#     lower) against POV-Ray's own Parse Time on the 200,000-object scene;
#  6. prints the tables (bench/report.py) and writes them to bench/results.md.
#
# Environment: REPS (repetitions, default 7, --quick 1), BUILD_DIR, POVC, IMGCOMPARE,
# POVC_REV (a description of the povc build for the report), BENCH_WORK (scratch folder,
# kept), BENCH_KEEP=1 (keep the scratch folder), BENCH_OUT (report file, default
# bench/results.md; --quick writes bench/results-quick.md, which is not committed).
# Timings only: nothing here is a test, and nothing here fails on a slow result.
set -euo pipefail

bench=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$bench")
quick=0
case "${1:-}" in
  "") ;;
  --quick) quick=1 ;;
  -h | --help) sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;$d'; exit 0 ;;
  *) echo "usage: bash bench/run.sh [--quick]" >&2; exit 2 ;;
esac

if ((quick)); then
  reps=${REPS:-1}
  div=4                                  # image sides divided by this
  out=${BENCH_OUT:-$bench/results-quick.md}   # ignored by git (bench/.gitignore)
else
  reps=${REPS:-7}
  div=1
  out=${BENCH_OUT:-$bench/results.md}
fi
thread_reps=$reps   # as many runs of each for the thread comparison as for the main one

# --- tools ----------------------------------------------------------------------------------
need() { command -v "$1" > /dev/null || { echo "bench: $1 is not installed ($2)" >&2; exit 2; }; }
need povray "apt-get install povray"
need python3 "apt-get install python3"
need g++ "apt-get install g++"

if [ -z "${POVC:-}" ] || [ -z "${IMGCOMPARE:-}" ]; then
  build=${BUILD_DIR:-$root/build}
  echo "bench: building povc and imgcompare (Release) in $build" >&2
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
  cmake --build "$build" -j"$(nproc)" --target povc imgcompare > /dev/null
  POVC=$build/tools/povc
  IMGCOMPARE=$build/tools/imgcompare
fi
POVC=$(realpath "$POVC")
IMGCOMPARE=$(realpath "$IMGCOMPARE")
if [ -z "${POVC_REV:-}" ]; then
  POVC_REV=$(git -C "$root" rev-parse --short HEAD 2> /dev/null || echo unknown)
  if [ -n "$(git -C "$root" status --porcelain -- ast grammar lower trace tools CMakeLists.txt 2> /dev/null)" ]; then
    POVC_REV="$POVC_REV + uncommitted changes"
  fi
fi

# --- scratch folder (POV-Ray writes only below the current folder and /tmp) --------------------
if [ -n "${BENCH_WORK:-}" ]; then
  work=$BENCH_WORK
  mkdir -p "$work"
  work=$(realpath "$work")
else
  work=$(mktemp -d /tmp/povc-bench.XXXXXX)
  [ "${BENCH_KEEP:-0}" = 1 ] || trap 'rm -rf "$work"' EXIT
fi
mkdir -p "$work/runs" "$work/img"
cd "$work"
# The timer every run goes through (bench/measure.cpp: GNU time's figures, to the microsecond).
g++ -O2 -o "$work/measure" "$bench/measure.cpp"
manifest=$work/manifest.tsv
: > "$manifest"

{
  echo -e "key\tvalue"
  echo -e "date\t$(date -u '+%Y-%m-%d %H:%M UTC')"
  echo -e "cpu\t$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n1)"
  echo -e "nproc\t$(nproc)"
  echo -e "memory\t$(free -g | awk '/^Mem:/ {print $2 " GB"}')"
  echo -e "povc\t$POVC_REV"
  echo -e "povray\t$(povray --version 2>&1 | grep -m1 '^POV-Ray')"
  echo -e "mode\t$( ((quick)) && echo quick || echo full), $reps repetition$( ((reps == 1)) || echo s)"
  echo -e "load_start\t$(cut -d' ' -f1-3 /proc/loadavg)"
  echo -e "niceness\t$(nice)"
  echo -e "autogroup_nice\t$(sed -n 's/.* nice //p' /proc/self/autogroup 2> /dev/null || echo 0)"
} > "$work/machine.tsv"

# --- scenes: name, generator arguments, width, height ----------------------------------------
scenes=(
  "sphereflake|sphereflake|1024|1024"
  "field_2000|field 2000|1024|768"
  "field_20000|field 20000|1024|768"
  "field_200000|field 200000|1024|768"
  "glass_500|glass 500|1024|768"
  "csg_10000|csg 10000|1024|768"
)
thread_scenes=(sphereflake field_20000 glass_500)   # povc with 1 thread against 2
field_scenes=(field_2000 field_20000 field_200000)  # time per ray against object count
parse_scene=field_200000                            # povc --check against POV-Ray's Parse Time

echo -e "scene\tobjects\tbytes\twidth\theight" > "$work/scenes.tsv"
for s in "${scenes[@]}"; do
  IFS='|' read -r name gen w h <<< "$s"
  # shellcheck disable=SC2086  # gen is the generator's arguments, split on purpose
  python3 "$bench/gen_scenes.py" $gen > "$name.pov"
  objects=$(grep -c -E '^(sphere|box|cylinder|cone|plane|difference) ' "$name.pov")
  echo -e "$name\t$objects\t$(stat -c %s "$name.pov")\t$((w / div))\t$((h / div))" >> "$work/scenes.tsv"
done
echo "bench: scenes in $work" >&2
column -t -s $'\t' "$work/scenes.tsv" | sed 's/^/  /' >&2

size_of() { awk -F'\t' -v n="$1" '$1 == n {print $4, $5}' "$work/scenes.tsv"; }

# run KIND SCENE TOOL THREADS REP COMMAND...: one timed run, recorded in the manifest.
run() {
  local kind=$1 scene=$2 tool=$3 threads=$4 rep=$5
  shift 5
  local base=runs/$kind.$scene.$tool.t$threads.$rep
  if ! "$work/measure" "$base.time" "$@" > "$base.out" 2> "$base.log"; then
    echo "bench: FAILED: $*" >&2
    tail -n 20 "$base.log" >&2
    exit 1
  fi
  echo -e "$kind\t$scene\t$tool\t$threads\t$rep\t$base.time\t$base.log" >> "$manifest"
}

povc_render() { # SCENE THREADS REP [KIND [OPTION...]]
  local scene=$1 threads=$2 rep=$3 kind=${4:-render} w h
  shift $(($# < 4 ? $# : 4))
  read -r w h < <(size_of "$scene")
  # The comparison reads the plain render's image; the other kinds write their own.
  local image="img/$scene.povc.t$threads.png"
  [ "$kind" = render ] || image="img/$scene.povc.$kind.t$threads.png"
  run "$kind" "$scene" povc "$threads" "$rep" "$POVC" --render "$scene.pov" -o "$image" -W "$w" -H "$h" \
    --threads "$threads" --compat povray37 --quiet --stats "$@"
}
povc_threads() { povc_render "$1" "$2" "$3" threads; }
# The same 2-thread run with each thread pinned to a core (--bind-threads).
povc_bound() { povc_render "$1" 2 "$2" bound --bind-threads; }
# povc_pair SCENE REP: two 1-thread runs at once, as separate processes. What they take over one
# alone is what the host gives two cores' worth of work that shares nothing: the ceiling of any
# program's 2-thread speed-up there.
povc_pair() {
  povc_render "$1" 1 "$2" pair_a &
  local first=$!
  povc_render "$1" 1 "$2" pair_b
  wait "$first"
}
povray_render() { # SCENE THREADS REP
  local w h
  read -r w h < <(size_of "$1")
  run render "$1" povray "$2" "$3" povray +I"$1.pov" +O"img/$1.povray.png" +W"$w" +H"$h" -D -A -GA \
    File_Gamma=1.0 +WT"$2"
}

# progress TEXT: a progress line on a terminal (rewritten in place), nothing otherwise.
progress() { if [ -t 2 ]; then printf '\r\033[Kbench: %s' "$*" >&2; fi; }
done_line() {
  if [ -t 2 ]; then printf '\r\033[K' >&2; fi
  echo "bench: $*" >&2
}

# --- 1. povc and POV-Ray, alternately, 2 threads ---------------------------------------------
for s in "${scenes[@]}"; do
  name=${s%%|*}
  for ((r = 1; r <= reps; r++)); do
    progress "$name: run $r of $reps, povc"
    povc_render "$name" 2 "$r"
    progress "$name: run $r of $reps, povray"
    povray_render "$name" 2 "$r"
  done
  # The conformance check: povc's picture against POV-Ray's.
  set +e
  "$IMGCOMPARE" "img/$name.povc.t2.png" "img/$name.povray.png" > "runs/compare.$name.txt" 2>&1
  echo "exit $?" >> "runs/compare.$name.txt"
  set -e
  echo -e "compare\t$name\timgcompare\t2\t1\t-\truns/compare.$name.txt" >> "$manifest"
  done_line "$name: $reps runs each; povc against POV-Ray: $(head -n1 "runs/compare.$name.txt")"
done

# --- 2. povc with 1 thread and with 2, alternately -------------------------------------------
for name in "${thread_scenes[@]}"; do
  for ((r = 1; r <= thread_reps; r++)); do
    progress "$name: threads, run $r of $thread_reps, 1 thread"
    povc_threads "$name" 1 "$r"
    progress "$name: threads, run $r of $thread_reps, 2 threads"
    povc_threads "$name" 2 "$r"
    progress "$name: threads, run $r of $thread_reps, 2 threads bound to cores"
    povc_bound "$name" "$r"
    progress "$name: threads, run $r of $thread_reps, two 1-thread runs at once"
    povc_pair "$name" "$r"
  done
  done_line "$name: $thread_reps runs with 1 thread, with 2, with 2 bound, and two 1-thread runs at once"
done

# --- 3. time per ray: the three fields in turn, 2 threads and 1 -------------------------------
# Their own runs, round robin: run one after another on a shared host, the scenes' times would
# also carry its drift over the minutes between them (field_2000's render measured 0.24 to 0.31 s
# in three full runs of the same build).
for ((r = 1; r <= reps; r++)); do
  for name in "${field_scenes[@]}"; do
    progress "time per ray: run $r of $reps, $name"
    povc_render "$name" 2 "$r" growth
    povc_render "$name" 1 "$r" growth
  done
done
done_line "time per ray: $reps runs of each field, 2 threads and 1"

# --- 4. parsing: povc --check, and POV-Ray's Parse Time on a 1x1 render ----------------------
for ((r = 1; r <= reps; r++)); do
  progress "$parse_scene: parse, run $r of $reps"
  run check "$parse_scene" povc 2 "$r" "$POVC" --check --stats --quiet "$parse_scene.pov"
  run parse "$parse_scene" povray 2 "$r" povray +I"$parse_scene.pov" +O"img/parse.png" +W1 +H1 -D -A \
    File_Gamma=1.0 +WT2
done
done_line "$parse_scene: $reps parses each"

echo -e "load_end\t$(cut -d' ' -f1-3 /proc/loadavg)" >> "$work/machine.tsv"

# --- 5. the report ---------------------------------------------------------------------------
python3 "$bench/report.py" "$work" --out "$out"
echo "bench: report written to $out" >&2
