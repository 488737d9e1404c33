#!/usr/bin/env bash
# Fuzzes the whole pipeline (tests/fuzz/fuzz_scene.cpp) with libFuzzer under AddressSanitizer
# and UndefinedBehaviorSanitizer: mutated scenes, starting from every scene the tests and
# scenes/ hold, with the language's keywords as a dictionary. Needs clang (apt-get install
# clang); not part of CI (its findings would depend on the run).
#
#   bash tools/fuzz.sh            # 10 minutes
#   FUZZ_SECONDS=3600 bash tools/fuzz.sh
#
# The corpus it grows is kept in build-fuzz/corpus between runs. An input that crashes, trips a
# sanitizer or runs over 10 s is written to build-fuzz/artifacts/; once fixed, it belongs in the
# tests as a case (tests/grammar or tests/cli), which ctest replays on every build.
set -euo pipefail
cd "$(dirname "$0")/.."

flags="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPOVC_FUZZ=ON \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" > /dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzz_scene

seeds=build-fuzz/seeds
mkdir -p "$seeds" build-fuzz/corpus build-fuzz/artifacts
for f in tests/grammar/cases/*.pov tests/grammar/cases/inc/*.inc tests/conformance/*.pov scenes/*.pov; do
  [ -e "$f" ] && cp "$f" "$seeds/$(basename "$(dirname "$f")")_$(basename "$f")"
done
# POV-Ray's sample scenes too, where povray-examples is installed (the real language at work).
if [ -d /usr/share/povray-3.7/scenes ]; then
  find -L /usr/share/povray-3.7/scenes -name '*.pov' | while read -r f; do
    cp "$f" "$seeds/sample_$(echo "${f#/usr/share/povray-3.7/scenes/}" | tr / _)"
  done
fi
# Every reserved word, each directive with its '#', and the punctuation around them.
{
  grep -o '"[A-Za-z_][A-Za-z_0-9]*"' grammar/keywords.h | sort -u
  printf '"#%s"\n' break case debug declare default else elseif end error fclose fopen for if ifdef ifndef \
    include local macro range read render statistics switch undef version warning while write
  printf '"%s"\n' '{' '}' '<' '>' '[' ']' ',' ';' '=' '(' ')' '+' '-' '*' '/' '?' ':' '&' '|' '!' '<=' '!=' \
    '//' '/*' '*/' '\"' '1e308' '1e-300' '-0' '0.5' 'x' 'y' 'z' 'pi' 'Name(' 'Name[0]'
} > build-fuzz/povray.dict

build-fuzz/tests/fuzz/fuzz_scene build-fuzz/corpus "$seeds" -dict=build-fuzz/povray.dict \
  -max_len=4096 -timeout=10 -rss_limit_mb=4096 -artifact_prefix=build-fuzz/artifacts/ \
  -max_total_time="${FUZZ_SECONDS:-600}" -print_final_stats=1
