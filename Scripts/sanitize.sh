#!/usr/bin/env bash
# Builds the VTK-free core, its unit tests and the fuzz target with
# AddressSanitizer and UndefinedBehaviorSanitizer in ./build-sanitize, and runs
# them (any report fails the run). Scripts/test.sh runs it after the main tests.
# The unit tests run as one process, so that each suite trains its database
# once (a database trained under the sanitizers takes minutes). Code runs
# some 25 times slower under the sanitizers, so the build is -O1 with line
# tables only, and two families of tests whose code the others exercise run
# in the main suite only: the furniture generator over every kind but two
# (kinds 0 and 3 stay) and the cross-validation of material suggestion.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${MESH2FAB_SANITIZE_BUILD_DIR:-$here/build-sanitize}"

bash "$here/Scripts/setup.sh" --deps
cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DMESH2FAB_CORE_ONLY=ON -DMESH2FAB_ENABLE_SANITIZERS=ON
cmake --build "$build_dir" -j"$(nproc)" --target Mesh2FabCoreTests FuzzObjParts
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$here/Scripts/lsan.supp:print_suppressions=0"
"$build_dir/bin/Mesh2FabCoreTests" --gtest_brief=1 \
  --gtest_filter='-AllKinds/FurnitureKinds.*/1:AllKinds/FurnitureKinds.*/2:AllKinds/FurnitureKinds.*/4:AllKinds/FurnitureKinds.*/5:AllKinds/FurnitureKinds.*/6:AllKinds/FurnitureKinds.*/7:AllKinds/FurnitureKinds.*/8:AllKinds/FurnitureKinds.*/9:AllKinds/FurnitureKinds.*/10:AllKinds/FurnitureKinds.*/11:MaterialSuggestion.RecoversTaggedMaterialsOfUnseenModels'
"$build_dir/bin/FuzzObjParts" --seconds 30 --seed 1 "$here/Testing/Fuzz/corpus"
echo "mesh2fab sanitizers: clean"
