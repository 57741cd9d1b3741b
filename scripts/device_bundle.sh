#!/usr/bin/env bash
# Prepares the NVIDIA check (scripts/device_check.sh) on this machine: builds Release, and packs
# the shadowlab and izb_tests binaries with every shared library they need except the C
# runtime (glibc stays the device's, so its Vulkan driver loads) into device-bundle/ (ignored
# by git, carried to the device machine; about 20 MiB compressed). The device machine has no
# network and may lack the Debian packages, so nothing is built there.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-device -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DSHADOWLAB_TEST_ONLY="gpu;render;shadow;izb" >/dev/null
cmake --build build-device -j"$(nproc)" --target shadowlab izb_tests
rm -rf device-bundle && mkdir -p device-bundle/bin device-bundle/lib
cp build-device/apps/shadowlab/shadowlab build-device/tests/izb/izb_tests device-bundle/bin/
strip device-bundle/bin/*
for exe in device-bundle/bin/*; do
    ldd "$exe" | awk '$3 ~ /^\// {print $3}'
done | sort -u | grep -Ev '/(libc|libm|libdl|libpthread|librt|ld-linux[^/]*)\.so' |
    xargs -I{} cp -L {} device-bundle/lib/
cp -r assets device-bundle/assets
tar -C device-bundle -cJf device-bundle.tar.xz bin lib assets
rm -rf device-bundle/bin device-bundle/lib device-bundle/assets
mv device-bundle.tar.xz device-bundle/
du -sh device-bundle
