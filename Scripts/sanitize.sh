#!/usr/bin/env bash
# Builds the VTK-free core, its unit tests and the fuzz target with
# AddressSanitizer and UndefinedBehaviorSanitizer in ./build-sanitize, and runs
# them (any report fails the run). Scripts/test.sh runs it after the main tests.
# The unit tests run as one process, so that each suite trains its database
# once (a database trained under the sanitizers takes minutes).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${MESH2FAB_SANITIZE_BUILD_DIR:-$here/build-sanitize}"

bash "$here/Scripts/setup.sh" --deps
cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMESH2FAB_CORE_ONLY=ON -DMESH2FAB_ENABLE_SANITIZERS=ON
cmake --build "$build_dir" -j"$(nproc)" --target Mesh2FabCoreTests FuzzObjParts
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
"$build_dir/bin/Mesh2FabCoreTests" --gtest_brief=1
"$build_dir/bin/FuzzObjParts" --seconds 30 --seed 1 "$here/Testing/Fuzz/corpus"
echo "mesh2fab sanitizers: clean"
