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
for f in tests/grammar/cases/*.pov tests/conformance/*.pov scenes/*.pov; do
  [ -e "$f" ] && cp "$f" "$seeds/$(basename "$(dirname "$f")")_$(basename "$f")"
done
# Every quoted word of the keyword tables, and the punctuation around them.
{
  grep -o '"[#A-Za-z_][A-Za-z_0-9]*"' grammar/keywords.h | sort -u
  printf '"%s"\n' '{' '}' '<' '>' ',' ';' '=' '(' ')' '+' '-' '*' '/' '#declare' '#local' '#version' \
    '//' '/*' '*/' '1e308' '1e-300' '-0' '0.5' 'x' 'y' 'z' 'pi'
} > build-fuzz/povray.dict

build-fuzz/tests/fuzz/fuzz_scene build-fuzz/corpus "$seeds" -dict=build-fuzz/povray.dict \
  -max_len=4096 -timeout=10 -rss_limit_mb=4096 -artifact_prefix=build-fuzz/artifacts/ \
  -max_total_time="${FUZZ_SECONDS:-600}" -print_final_stats=1
