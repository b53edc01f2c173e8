#!/usr/bin/env bash
# Installs the Debian 12 packages the build, the tests and the console need — only those missing.
# Idempotent and non-interactive; run as root or with sudo available.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config clang-format
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev qt6-multimedia-dev qt6-tools-dev qt6-tools-dev-tools
  qt6-l10n-tools linguist-qt6
  # qt6-charts-dev needs Qt6OpenGL's CMake files but does not depend on them (Debian 12)
  libopencv-dev opencv-data opencv-doc
  libeigen3-dev libbullet-dev
  espeak-ng libespeak-ng-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri mesa-common-dev
  fonts-dejavu-core
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
