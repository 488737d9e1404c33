#!/usr/bin/env bash
# Builds povc and its tests with AddressSanitizer and UndefinedBehaviorSanitizer in
# build-sanitize/ and runs the tests there: an invalid memory access or undefined behaviour
# anywhere the tests reach stops that test with a report, and it fails. Run after
# tools/setup.sh (it needs the same packages). About 6 minutes on 2 cores.
#
# Two tests are left out, because they measure memory and the sanitizer changes what they
# measure (its shadow memory and its quarantine of freed blocks): "large pages: a block made
# after one is freed takes no more memory" (resident set size) and cli/out_of_memory (renders
# under a 20-40 MB address-space limit). The plain build runs both.
set -euo pipefail
cd "$(dirname "$0")/.."

flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
# The hostile suite (tests/hostile) runs a smaller sample here: a sanitized povc takes some
# 0.3 s a run, ten times the plain one's.
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="$flags" -DPOVC_HOSTILE_MUTANTS=2 -DPOVC_HOSTILE_EVERY=3 > /dev/null
cmake --build build-sanitize -j"$(nproc)"
# The flags took: a build without them would pass these tests and prove nothing.
# ldd's output is read whole first: piped into grep -q, which stops at the first match, ldd
# could be killed by SIGPIPE, and pipefail would count that as the check failing.
for binary in build-sanitize/tools/povc build-sanitize/tests/povc_unit; do
  libraries="$(ldd "$binary")"
  grep -q 'libasan' <<< "$libraries" || { echo "sanitize: $binary is not built with AddressSanitizer" >&2; exit 1; }
  grep -q 'libubsan' <<< "$libraries" || { echo "sanitize: $binary is not built with UBSan" >&2; exit 1; }
done

# No leak check: povc deliberately never frees --dump-ast's AST nor the IR it renders (tools/povc.cpp
# says why).
export ASAN_OPTIONS=detect_leaks=0
export UBSAN_OPTIONS=print_stacktrace=1
ctest --test-dir build-sanitize --output-on-failure -j2 \
  -E '^(large pages: a block made after one is freed takes no more memory|cli/out_of_memory)$'
