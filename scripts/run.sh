#!/usr/bin/env bash
# The main job: installs what is missing, builds, and renders the built-in default scene to out/.
# Extra arguments go to `shadowlab render` (e.g. --scene FILE --width 1920 --height 1080).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh build
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
./build/apps/shadowlab/shadowlab render --out out "$@"
