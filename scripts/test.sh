#!/usr/bin/env bash
# Sets everything up, builds, and runs the whole test suite.
#   scripts/test.sh             Release build in build/
#   scripts/test.sh --sanitize  AddressSanitizer + UBSan build in build-asan/
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
if [ "${1:-}" = "--sanitize" ]; then
  # The app and benchmarks add nothing to what the sanitizers check in the engine.
  bash scripts/build.sh build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSINEW_SANITIZE=ON \
    -DSINEW_BUILD_BENCHMARKS=OFF -DSINEW_BUILD_STUDIO=OFF
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
  # The peer tests time and load MuJoCo's library, which is not built with the sanitizers; the
  # engine code they reach is covered by the wrapping tests.
  ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -LE 'studio|peer'
else
  bash scripts/build.sh build
  ctest --test-dir build --output-on-failure -j"$(nproc)"
fi
