#!/usr/bin/env bash
# Sets everything up, builds, and runs the whole test suite.
#   scripts/test.sh             Release build in build/
#   scripts/test.sh --sanitize  AddressSanitizer + UBSan build in build-asan/
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
if [ "${1:-}" = "--sanitize" ]; then
  # The app and benchmarks add nothing to what the sanitizers check in the engine, and the
  # MuJoCo comparison times a library that is not built with them (the engine code it reaches
  # is covered by the wrapping tests). -O1 -g1: instrumented -O2 -g compiles twice as slowly
  # (claims_test.cpp: 86 s against 42 s) and the stack traces keep their file:line.
  bash scripts/build.sh build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSINEW_SANITIZE=ON \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DSINEW_BUILD_BENCHMARKS=OFF -DSINEW_BUILD_STUDIO=OFF -DSINEW_BUILD_PEER=OFF -DSINEW_BUILD_PYTHON=OFF
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
  ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -LE studio
else
  bash scripts/build.sh build
  ctest --test-dir build --output-on-failure -j"$(nproc)"
fi
