#!/usr/bin/env bash
# Installs every Debian 12 package shadowlab needs. Idempotent; run as root (or with sudo).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  # Vulkan: loader, headers, Mesa lavapipe (CPU) driver, validation layers, GLSL compiler
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools glslang-tools spirv-tools
  # shader interfaces reflected from SPIR-V (descriptor layouts, push-constant sizes)
  libspirv-cross-c-shared-dev
  # scenes
  libtinygltf-dev nlohmann-json3-dev libstb-dev libtinyobjloader-dev libmeshoptimizer-dev
  # maths, images, reference ray tracer, tests
  libglm-dev libopenexr-dev libpng-dev libembree-dev libtbb-dev libgtest-dev
  # viewer
  libglfw3-dev libimgui-dev xvfb xauth
  # comparison reports: plots; videos of sequences (VP9/WebM) and the font of their labels;
  # the report's browser test
  gnuplot-nox ffmpeg fonts-dejavu-core chromium
  # one sweep's shards on several machines (scripts/compare_parallel.sh): GNU parallel, and
  # rsync, which copies a remote shard's results back
  parallel rsync
  # malformed-glTF corpus used by the loader tests
  assimp-testmodels
  # the parsers' fuzzers (scripts/fuzz.sh): clang and its libFuzzer runtime
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
