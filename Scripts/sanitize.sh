#!/usr/bin/env bash
# Builds the VTK-free core, its unit tests, benchmarks and fuzz target with
# AddressSanitizer and UndefinedBehaviorSanitizer in ./build-sanitize, and runs
# them (any report fails the run). Scripts/test.sh runs it after the main tests.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${MESH2FAB_SANITIZE_BUILD_DIR:-$here/build-sanitize}"

bash "$here/Scripts/setup.sh" --deps
cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMESH2FAB_CORE_ONLY=ON -DMESH2FAB_ENABLE_SANITIZERS=ON
cmake --build "$build_dir" -j"$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
cd "$build_dir"
ctest --output-on-failure -j"$(nproc)"
