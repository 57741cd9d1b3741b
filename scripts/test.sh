#!/usr/bin/env bash
# Every test: installs what is missing, builds, runs the loader and graph suites under
# AddressSanitizer/UndefinedBehaviorSanitizer, then the whole suite (GPU tests on lavapipe
# with validation layers), then the parsers' fuzzers for 60 s each. Exits non-zero when any
# test fails or a fuzzer finds anything.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
# setup.sh installed Chromium: the report's browser tests must run, not skip.
export SHADOWLAB_REQUIRE_BROWSER=1
jobs=$(nproc)

# Sanitizers: the malformed-input corpus must load or be refused without crashes or leaks.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHADOWLAB_SANITIZE=ON \
      -DSHADOWLAB_TEST_ONLY="scene;graph" >/dev/null
cmake --build build-asan -j"$jobs" --target scene_tests graph_tests
ctest --test-dir build-asan --output-on-failure -j"$jobs"

bash scripts/build.sh build
ctest --test-dir build --output-on-failure -j"$jobs"

# Fuzzers: the glTF, OBJ and scene-file parsers, 60 s each under ASan/UBSan, no finding.
bash scripts/fuzz.sh 60
