#!/usr/bin/env bash
# Installs the build into a fresh prefix, builds a downstream program with
# find_package(Mesh2Fab) against it and runs it; then runs the installed
# command line and imports the installed Python package.
#
#   test_install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1"
source="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$source/Testing/Install/downstream" -B "$work/downstream" \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/downstream" -j2 > "$work/build.log"
LD_LIBRARY_PATH="$work/prefix/lib" "$work/downstream/downstream"
# The installed command line finds its libraries and the installed database.
"$work/prefix/bin/mesh2fab" database info | head -2
"$work/prefix/bin/mesh2fab" reform "$source/Data/ikea/table_lack" --to metal --out "$work/out" --no-picture
test -f "$work/out/cutlist.csv"
test -f "$work/prefix/share/mesh2fab/macros/Mesh2FabPipeline.py"
test -f "$work/prefix/lib/cmake/Mesh2Fab/Mesh2FabConfigVersion.cmake"
PYTHONPATH="$work/prefix/lib/python3/dist-packages" LD_LIBRARY_PATH="$work/prefix/lib" \
  /usr/bin/python3 -c "import mesh2fab; print('installed python package:', mesh2fab.vtkMesh2FabReform.__name__)"
echo "install ok"
