#!/usr/bin/env bash
# The C++ tests under AddressSanitizer (with leak detection) and
# UndefinedBehaviorSanitizer (any finding aborts), in build/asan. Needs the
# packages scripts/setup.sh installs; CI runs it after the test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --test >/dev/null
cmake=.venv/bin/cmake
$cmake -S . -B build/asan -G Ninja -DCMAKE_MAKE_PROGRAM="$(pwd)/.venv/bin/ninja" \
  -DNDACATCH_BUILD_TESTS=ON -DNDACATCH_BUILD_PYTHON=OFF -DNDACATCH_SANITIZE=ON \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
$cmake --build build/asan -j2
echo "== ctest under ASan + UBSan =="
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 .venv/bin/ctest --test-dir build/asan -j2 --output-on-failure
