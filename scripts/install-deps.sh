#!/usr/bin/env bash
# Installs, from Debian 12's archive, exactly the packages this project needs.
# Idempotent: prints "all N packages present" and does nothing when they are installed.
# Usage: scripts/install-deps.sh [--print]   (--print lists the packages and exits)
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config clang libclang-rt-14-dev clang-format
  # Vulkan: loader, Mesa's lavapipe (CPU device), validation layer, GLSL compiler, vulkaninfo
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools vulkan-tools
  # window system, headless display and a small window manager (minimise) for the window tests
  libglfw3-dev xvfb xauth jwm
  # Dear ImGui (libimgui.a, headers, and the GLFW and Vulkan backend sources framework/ui compiles)
  libimgui-dev
  # header-only and asset libraries (CLI11: the command-line parser)
  libglm-dev libtinygltf-dev libtinyobjloader-dev libstb-dev nlohmann-json3-dev libcli11-dev
  # exact oracle and ray ground truth
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev libeigen3-dev libembree-dev
  # SIMD (Google Highway: the batched box filter of fw::collision)
  libhwy-dev
  # convex hulls of the hull shape (qhull's reentrant C library, libqhull_r)
  libqhull-dev
  # tests and benchmarks (FCL and Bullet are benchmark peers)
  libgtest-dev libgmock-dev libbenchmark-dev libfcl-dev libbullet-dev
  # benchmark plots (scripts/bench.sh)
  gnuplot-nox
  # judging campaigns over cores and hosts (scripts/campaign.sh)
  parallel
  # the report page's tests (tests/report: headless Chromium)
  chromium
)

if [[ "${1:-}" == "--print" ]]; then printf '%s\n' "${packages[@]}"; exit 0; fi
if [[ "${1:-}" == "--help" || "${1:-}" == "-h" ]]; then
  sed -n '2,4p' "$0" | sed 's/^# \{0,1\}//'; exit 0
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} missing package(s): ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "install-deps: done"
