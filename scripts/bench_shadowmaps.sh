#!/usr/bin/env bash
# Benchmarks of the shadow-map techniques (docs/BENCHMARKS.md, "Shadow maps"): time per pass of
# every shadowmap filter at 2048/4096/8192 texels (EVSM: 2048/4096; at 8192 its 3 GiB of moment
# maps exceed what lavapipe's 2 GiB heap allows and are refused) and of cascades 1-4, at
# 1920x1080 on the default scene and Sponza.
# Usage: scripts/bench_shadowmaps.sh [OUT_DIR]   (JSON per run in OUT_DIR, default bench-out/)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-bench-out}
mkdir -p "$out"
bin=build/apps/shadowlab/shadowlab
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
for scene in default assets/scenes/sponza.json; do
    tag=$(basename "$scene" .json)
    for filter in hard pcf2x2 pcf poisson evsm; do
        res=2048,4096,8192
        [ "$filter" = evsm ] && res=2048,4096
        "$bin" bench --technique shadowmap --scene "$scene" --size 1920x1080 \
            --sweep shadowmap.resolution=$res --set shadowmap.filter=$filter \
            --frames 3 --warmup 1 --out "$out/shadowmap_${tag}_${filter}.json"
    done
    "$bin" bench --technique cascades --scene "$scene" --size 1920x1080 \
        --sweep cascades.count=1,2,3,4 --frames 3 --warmup 1 --out "$out/cascades_${tag}.json"
done
