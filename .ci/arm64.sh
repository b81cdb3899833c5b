#!/usr/bin/env bash
# The detector built for arm64 with Debian's cross compiler, its tests run under qemu-user:
#   .ci/arm64.sh [BUILD_DIR]   (default build-arm64; installs what is missing, as root or sudo)
# Only the pure detector and the tests that need nothing else (DOCKRING_CORE_ONLY): Debian's
# arm64 OpenCV imgcodecs/calib3d packages cannot be installed beside the amd64 ones.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-arm64}
packages=(g++-aarch64-linux-gnu qemu-user libopencv-core-dev:arm64 libopencv-imgproc-dev:arm64)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  dpkg --print-foreign-architectures | grep -qx arm64 || $sudo dpkg --add-architecture arm64
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DDOCKRING_CORE_ONLY=ON \
  -DCMAKE_TOOLCHAIN_FILE="$PWD/cmake/aarch64-linux-gnu.cmake"
cmake --build "$build" -j"$(nproc)"
readelf -h "$build/tests/detector/detector_tests" | grep -q "Machine: *AArch64" ||
  { echo "arm64: $build/tests/detector/detector_tests is not an arm64 executable" >&2; exit 1; }
# OpenCV's TBB pool never returns from its first loop under qemu-user 7.2: OpenCV runs serially.
(cd "$build" && DOCKRING_TEST_OPENCV_THREADS=0 ctest --output-on-failure -j"$(nproc)" --timeout 600)
