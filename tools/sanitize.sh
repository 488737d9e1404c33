#!/usr/bin/env bash
# Builds povc and its tests with AddressSanitizer and UndefinedBehaviorSanitizer in
# build-sanitize/ and runs the tests there: an invalid memory access or undefined behaviour
# anywhere the tests reach stops that test with a report, and it fails. Run after
# tools/setup.sh (it needs the same packages). About 6 minutes on 2 cores.
#
# One test is left out, because it measures memory and the sanitizer changes what it measures
# (its shadow memory and its quarantine of freed blocks): cli/out_of_memory (renders under a
# 20-40 MB address-space limit). The plain build runs it. povc's own operator new
# (tools/large_pages.cpp) is not linked here (CMake's POVC_LARGE_PAGES=AUTO), and povc frees
# everything before it exits, so the leak check is on; tests/sanitizer proves both.
set -euo pipefail
cd "$(dirname "$0")/.."

flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
# The hostile suite (tests/hostile) and cli/expression_cache run a smaller sample here: a sanitized povc takes some
# 0.3 s a run, ten times the plain one's.
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="$flags" -DPOVC_HOSTILE_MUTANTS=2 -DPOVC_HOSTILE_EVERY=3 -DPOVC_EXPR_CACHE_EVERY=12 > /dev/null
cmake --build build-sanitize -j"$(nproc)"
# The flags took: a build without them would pass these tests and prove nothing.
# ldd's output is read whole first: piped into grep -q, which stops at the first match, ldd
# could be killed by SIGPIPE, and pipefail would count that as the check failing.
for binary in build-sanitize/tools/povc build-sanitize/tests/povc_unit build-sanitize/tests/sanitizer/sanitizer_selftest; do
  libraries="$(ldd "$binary")"
  grep -q 'libasan' <<< "$libraries" || { echo "sanitize: $binary is not built with AddressSanitizer" >&2; exit 1; }
  grep -q 'libubsan' <<< "$libraries" || { echo "sanitize: $binary is not built with UBSan" >&2; exit 1; }
done

export ASAN_OPTIONS=detect_leaks=1
export UBSAN_OPTIONS=print_stacktrace=1
ctest --test-dir build-sanitize --output-on-failure -j2 \
  -E '^cli/out_of_memory$'
