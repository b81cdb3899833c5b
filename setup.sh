#!/usr/bin/env bash
# dockring set-up: installs what a fresh Debian 12 machine lacks, builds, then
#   ./setup.sh demo   runs the default: the bundled approach clip, detected, to a window or an MP4
#   ./setup.sh test   runs the whole test suite (ctest)
#   ./setup.sh fuzz [SECONDS]   adds clang, runs each libFuzzer target SECONDS (tests/fuzz/run.sh)
# Run as root, or as a user who may use sudo, for the package step.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(build-essential cmake pkg-config
  libopencv-dev libopencv-contrib-dev libeigen3-dev
  nlohmann-json3-dev libcli11-dev catch2
  libv4l-dev libaravis-dev libusb-1.0-0-dev aravis-tools-cli aravis-tools libglfw3-dev
  libimgui-dev fonts-dejavu-core
  ffmpeg xvfb xauth imagemagick xdotool tesseract-ocr
  slurm-wlm munge
  libgstreamer1.0-dev libgstreamer-plugins-base1.0-dev libgstrtspserver-1.0-dev
  gstreamer1.0-tools gstreamer1.0-plugins-base
  gstreamer1.0-plugins-good gstreamer1.0-plugins-ugly gstreamer1.0-libav)

install_packages() {
  local missing=()
  [ "${1:-}" = fuzz ] && PACKAGES+=(clang libclang-rt-14-dev)
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "setup: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
}

build() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
  cmake --build build -j"$(nproc)"
}

case "${1:-}" in
  demo)
    install_packages
    build
    ./build/dockring
    ;;
  test)
    install_packages
    build
    (cd build && ctest --output-on-failure -j"$(nproc)")
    ;;
  fuzz)
    install_packages fuzz
    tests/fuzz/run.sh "${2:-60}"
    ;;
  *)
    echo "usage: $0 demo|test|fuzz [SECONDS]" >&2
    exit 2
    ;;
esac
