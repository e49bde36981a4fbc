#!/usr/bin/env bash
# Installs everything fixedgl builds, tests and compares against, from Debian 12's archive.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git python3
  libosmesa6-dev libgl-dev libglu1-mesa-dev mesa-common-dev khronos-api
  libglfw3-dev libx11-dev libxrandr-dev libglm-dev libopenimageio-dev zlib1g-dev
  libglut-dev libglew-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth
  clang libclang-rt-14-dev
)
# --print-packages: the list alone (.ci/run installs it itself, unconditionally).
if [[ ${1:-} == --print-packages ]]; then
  printf '%s\n' "${packages[@]}"
  exit 0
fi
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "setup-debian.sh: run as root or install sudo" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update
  "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
else
  echo "setup-debian.sh: all packages present"
fi
