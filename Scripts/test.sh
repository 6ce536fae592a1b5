#!/usr/bin/env bash
# Sets up (packages, configure, build) and runs the whole test suite, then the
# sanitizer build of the core (Scripts/sanitize.sh; MESH2FAB_SKIP_SANITIZERS=1
# skips it). Rendering tests need an X display: they run under xvfb-run.
# -noreset: Xvfb otherwise resets when its last client leaves, and a test that
# connects during the reset finds no display.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${MESH2FAB_BUILD_DIR:-$here/build}"
"$here/Scripts/setup.sh"
cd "$build_dir"
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --output-on-failure -j"$(nproc)" "$@"
if [ "${MESH2FAB_SKIP_SANITIZERS:-0}" != "1" ]; then
  bash "$here/Scripts/sanitize.sh"
fi
