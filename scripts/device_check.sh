#!/usr/bin/env bash
# The NVIDIA check, one command under 10 minutes on a machine with an NVIDIA GPU: the IZB
# tests (the `hardware` conservative path included, which lavapipe cannot run) and the IZB
# benchmark (per-pass times, optimisation ratios, depth-only floor, the three conservative
# paths) at 1920x1080. Prepare with `bash scripts/device_bundle.sh` here, then run
#   bash scripts/device_check.sh          (carry: device-bundle)
# Results go to $OUT (default out/device): test log, bench JSON and Markdown.
set -uo pipefail
cd "$(dirname "$0")/.."
out=${OUT:-out/device}
mkdir -p "$out"
work=$(mktemp -d)
tar -C "$work" -xJf device-bundle/device-bundle.tar.xz
export LD_LIBRARY_PATH="$work/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
# The device's own Vulkan loader wins when it has one (it knows the driver's ICD).
if ldconfig -p | grep -q 'libvulkan.so.1 '; then rm -f "$work/lib/libvulkan.so.1"; fi
if [ -z "${VK_DRIVER_FILES:-}" ] && [ -f /usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json ]; then
    export VK_DRIVER_FILES=/usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json
fi
bin="$work/bin"
{ nvidia-smi -L || true; "$bin/shadowlab" devices; } 2>&1 | tee "$out/devices.txt"
gpu=$("$bin/shadowlab" devices | grep -iv llvmpipe | head -n1)
if [ -z "$gpu" ]; then
    echo "device_check: no Vulkan device other than lavapipe; see $out/devices.txt" >&2
    exit 2
fi
status=0
timeout 180 "$bin/izb_tests" 2>&1 | tee "$out/izb_tests.txt" || status=1
# Sponza lives in ../shared, which does not travel; the 1M hairball is generated.
for scene in default "$work/assets/scenes/hairball.json"; do
    name=$(basename "$scene" .json)
    timeout 150 "$bin/shadowlab" bench --device "$gpu" --scene "$scene" \
        --size 1280x720 --size 1920x1080 --sweep izb.grid=1024,2048,4096 --ablate-at 2048 \
        --ablate izb.cull=false --ablate izb.nlcull=false --ablate izb.earlyout=false \
        --ablate izb.layout=compact --ablate izb.conservative=geometry \
        --ablate izb.conservative=bbox --floor --frames 9 --warmup 3 \
        --out "$out/bench-$name.json" 2>&1 | tee "$out/bench-$name.md" || status=1
    timeout 60 "$bin/shadowlab" bench --device "$gpu" --scene "$scene" --size 1920x1080 \
        --sweep izb.spp=1,32 --ablate-at 32 --ablate izb.coverage=lut --ablate izb.insert=approx \
        --frames 9 --warmup 3 --out "$out/bench32-$name.json" 2>&1 | tee "$out/bench32-$name.md" || status=1
done
exit $status
