#!/usr/bin/env bash
# Sets up (packages, configure, build) and runs the main job on a bundled
# model: the IKEA STEFAN chair (Data/ikea, CC-BY-4.0) reformed to metal, written to out/.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${MESH2FAB_BUILD_DIR:-$here/build}"
"$here/Scripts/setup.sh"
out="${1:-$here/out/chair_stefan}"
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
  "$build_dir/bin/mesh2fab" reform "$here/Data/ikea/chair_stefan" --to metal --out "$out" --overwrite
