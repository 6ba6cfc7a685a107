#!/usr/bin/env bash
# Fuzz smoke run (docs/robustness.md#fuzzing): configure a clang build with
# coverage instrumentation + ASan + UBSan, build the two libFuzzer harnesses
# and run each for a bounded time.
#
#   tests/fuzz/run_smoke.sh [BUILD_DIR] [SECONDS_PER_HARNESS]
#
# Defaults: /tmp/build-fuzz, 60 s.  HARNESSES (default "fuzz_parse_case
# fuzz_analyze") selects the harnesses; CI runs the parser harness only,
# which needs no CGAL and so builds in about a minute.  Exit status non-zero if a harness found a
# crash; the reproducer is written to BUILD_DIR/fuzz-artifacts/.
# Reproduce one input:  BUILD_DIR/tests/fuzz/fuzz_analyze FILE
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
build=${1:-/tmp/build-fuzz}
secs=${2:-60}
jobs=${JOBS:-2}
if (( secs > 60 )); then echo "run_smoke.sh: at most 60 s per harness" >&2; secs=60; fi

# -O1: CGAL compiled with clang + sanitizers is slow to build at -O2.
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined"
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags" -DWRENCHCERT_BUILD_BENCH=OFF -DWRENCHCERT_BUILD_TESTS=ON >/dev/null
harnesses=${HARNESSES:-fuzz_parse_case fuzz_analyze}
# shellcheck disable=SC2086
cmake --build "$build" -j"$jobs" --target $harnesses

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
mkdir -p "$build/fuzz-artifacts"
for h in $harnesses; do
  work="$build/fuzz-corpus/$h"  # new inputs go here, never into the source tree
  mkdir -p "$work"
  echo "== $h: ${secs} s"
  if ! "$build/tests/fuzz/$h" "$work" "$here/corpus" "$here/regressions" \
        -dict="$here/case.dict" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
        -max_len=4096 -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$h-"; then
    echo "== $h: FAILED (see $build/fuzz-artifacts/)" >&2
    status=1
  fi
done
exit $status
