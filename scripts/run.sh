#!/usr/bin/env bash
# The main job: installs what is missing, builds, and writes the comparison report of every
# technique on the built-in default scenes to report/ (open report/index.html).
# Extra arguments go to `shadowlab compare` (e.g. --sweep assets/sweeps/duality.json --out DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# The command line only: the tests are not needed for the report.
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"$(nproc)" --target shadowlab
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
./build/apps/shadowlab/shadowlab compare --out report "$@"
