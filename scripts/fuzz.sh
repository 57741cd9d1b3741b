#!/usr/bin/env bash
# Fuzzes the scene parsers (glTF, OBJ, scene files) with libFuzzer under AddressSanitizer and
# UndefinedBehaviorSanitizer, each for SECONDS (default 60), from a seed corpus: the project's
# seeds (tests/fuzz/seeds), its own scene files and meshes, and, where installed, assimp's test
# models (malformed files included). Exits non-zero on any finding; the input that caused it
# is kept in build-fuzz/findings/ (reproduce: build-fuzz/tests/fuzz/fuzz_NAME FILE).
#   bash scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=build-fuzz
CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSHADOWLAB_FUZZ=ON -DSHADOWLAB_TESTS=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target fuzz_gltf fuzz_obj fuzz_scene_file

# seed NAME DIR... : copies the regular files of each existing DIR (matching the target's
# extensions, at most 256 KiB each) into the target's working corpus.
seed() {
    local name=$1 pattern=$2
    shift 2
    mkdir -p "$build/corpus/$name"
    for dir in "$@"; do
        [ -d "$dir" ] || continue
        find "$dir" -type f -size -256k -regextype posix-extended -iregex "$pattern" \
            -exec cp -t "$build/corpus/$name" {} + 2>/dev/null || true
    done
}
seed gltf '.*\.(gltf|glb)' tests/fuzz/seeds/gltf /usr/share/assimp/models/glTF2
seed obj '.*\.obj' tests/fuzz/seeds/obj assets/scenes /usr/share/assimp/models/OBJ
seed scene_file '.*\.json' tests/fuzz/seeds/scene assets/scenes

mkdir -p "$build/findings"
status=0
for name in gltf obj scene_file; do
    echo "fuzz: $name for ${seconds} s ($(ls "$build/corpus/$name" | wc -l) seeds)"
    # -rss_limit_mb / -malloc_limit_mb: an input that makes a loader allocate gigabytes is a
    # finding (it must be refused first); -timeout: so is one that takes 10 s (a hang).
    if ! ASAN_OPTIONS=detect_leaks=1 "$build/tests/fuzz/fuzz_$name" "$build/corpus/$name" \
        -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
        -malloc_limit_mb=1024 -artifact_prefix="$build/findings/${name}-" -print_final_stats=1 \
        >"$build/fuzz_$name.log" 2>&1; then
        echo "fuzz: $name FOUND A PROBLEM; log: $build/fuzz_$name.log" >&2
        tail -n 40 "$build/fuzz_$name.log" >&2
        status=1
    else
        grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build/fuzz_$name.log" |
            tr '\n' ' ' && echo
    fi
done
exit $status
