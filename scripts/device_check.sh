#!/usr/bin/env bash
# The NVIDIA check, one command under 10 minutes on a machine with an NVIDIA GPU: the IZB
# tests (the `hardware` conservative path included, which lavapipe cannot run), the IZB
# benchmark (per-pass times, optimisation ratios, depth-only floor, the three conservative
# paths, the raster and compute traversals at 1 and 32 spp) at 1920x1080, and the warp-model
# calibration: every fitting of the duality study with its exact work counters, and the cost
# model (time = a triangles_drawn + b traverse_fragments + c simt_steps_wN + d
# samples_inserted, per pass) fitted on the GPU, so "warp steps track GPU time" is answered
# by one run. Prepare with `bash scripts/device_bundle.sh` here, then run
#   bash scripts/device_check.sh          (carry: device-bundle)
# Results go to $OUT (default out/device): test log, bench JSON and Markdown, cost.md.
#   bash scripts/device_check.sh --dry    every step on this machine's build/ and lavapipe, at
#                                         a small size (tests/apps runs it: the script works
#                                         before a GPU is ever lent)
set -uo pipefail
cd "$(dirname "$0")/.."
out=${OUT:-out/device}
mkdir -p "$out"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
dry=0
[ "${1:-}" = "--dry" ] && dry=1
if [ $dry = 1 ]; then
    bin=${SHADOWLAB_BUILD:-build}
    shadowlab="$bin/apps/shadowlab/shadowlab"
    izb_tests="$bin/tests/izb/izb_tests"
    assets=assets
    gpu=llvmpipe
    sizes=(--size 96x54)
    big=(--size 96x54)
    timing=(--frames 1 --warmup 0)
    grids=izb.grid=128,256
    test_filter=--gtest_filter=IzbWorkTest.*
else
    work=$(mktemp -d)
    tar -C "$work" -xJf device-bundle/device-bundle.tar.xz
    export LD_LIBRARY_PATH="$work/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
    # The device's own Vulkan loader wins when it has one (it knows the driver's ICD).
    if ldconfig -p | grep -q 'libvulkan.so.1 '; then rm -f "$work/lib/libvulkan.so.1"; fi
    if [ -z "${VK_DRIVER_FILES:-}" ] && [ -f /usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json ]; then
        export VK_DRIVER_FILES=/usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json
    fi
    shadowlab="$work/bin/shadowlab"
    izb_tests="$work/bin/izb_tests"
    assets="$work/assets"
    { nvidia-smi -L || true; "$shadowlab" devices; } 2>&1 | tee "$out/devices.txt"
    gpu=$("$shadowlab" devices | grep -iv llvmpipe | head -n1)
    if [ -z "$gpu" ]; then
        echo "device_check: no Vulkan device other than lavapipe; see $out/devices.txt" >&2
        exit 2
    fi
    sizes=(--size 1280x720 --size 1920x1080)
    big=(--size 1920x1080)
    timing=(--frames 9 --warmup 3)
    grids=izb.grid=1024,2048,4096
    test_filter=
fi
status=0
timeout 180 "$izb_tests" $test_filter 2>&1 | tee "$out/izb_tests.txt" || status=1
# Sponza lives in ../shared, which does not travel; the 1M hairball is generated.
for scene in default "$assets/scenes/hairball.json"; do
    name=$(basename "$scene" .json)
    [ $dry = 1 ] && [ "$name" = hairball ] && continue  # 1M triangles: minutes on lavapipe
    timeout 150 "$shadowlab" bench --device "$gpu" --scene "$scene" \
        "${sizes[@]}" --sweep "$grids" --ablate-at "${grids##*,}" \
        --ablate izb.cull=false --ablate izb.nlcull=false --ablate izb.earlyout=false \
        --ablate izb.layout=compact --ablate izb.conservative=geometry \
        --ablate izb.conservative=bbox --ablate izb.traverse=compute --floor "${timing[@]}" \
        --out "$out/bench-$name.json" 2>&1 | tee "$out/bench-$name.md" || status=1
    timeout 60 "$shadowlab" bench --device "$gpu" --scene "$scene" "${big[@]}" \
        --sweep izb.spp=1,32 --ablate-at 32 --ablate izb.coverage=lut --ablate izb.insert=approx \
        --ablate izb.traverse=compute \
        "${timing[@]}" --out "$out/bench32-$name.json" 2>&1 | tee "$out/bench32-$name.md" || status=1
done
# The warp-model calibration: every fitting (one grid, cascades 2-4, the hot spot, 32 spp) on
# the dueling and grazing views, counters from untimed frames, one cost model over all runs.
timeout 240 "$shadowlab" bench --device "$gpu" \
    --scene "$assets/scenes/stress/default_dueling.json" \
    --scene "$assets/scenes/stress/default_grazing.json" "${sizes[@]}" \
    --sweep izb.fit=scene,samples,cascades --ablate-at samples --ablate izb.hotspot=2 \
    --ablate izb.spp=32 --ablate izb.grid=1024 --fit-cost "${timing[@]}" \
    --out "$out/cost.json" 2>&1 | tee "$out/cost.md" || status=1
grep -q '"cost_model"' "$out/cost.json" 2>/dev/null || { echo "device_check: no cost model" >&2; status=1; }
exit $status
