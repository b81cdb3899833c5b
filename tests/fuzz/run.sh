#!/usr/bin/env bash
# Builds the libFuzzer targets with clang, ASan and UBSan in build-fuzz/ and runs each for
# SECONDS (default 60) from its committed seed corpus (tests/fuzz/corpus/TARGET). Fails on any
# crash, leak, timeout or sanitizer report; the input that did it is left in build-fuzz/.
#   tests/fuzz/run.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(detector_fuzz config_fuzz readers_fuzz)

cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DDOCKRING_FUZZ=ON -DDOCKRING_SANITIZE=address,undefined -DDOCKRING_BUILD_TESTS=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]}"

# OpenCV's decoders would allocate for any size a header claims; 4 Mpixels bounds them.
export OPENCV_IO_MAX_IMAGE_PIXELS=4000000
export ASAN_OPTIONS=detect_leaks=1:alloc_dealloc_mismatch=0
export LSAN_OPTIONS="suppressions=$PWD/.ci/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
for target in "${targets[@]}"; do
  corpus="build-fuzz/corpus/$target"
  mkdir -p "$corpus"
  echo "== $target, ${seconds} s"
  rc=0
  (cd build-fuzz && "./tests/fuzz/$target" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=4096 -print_final_stats=1 "corpus/$target" "../tests/fuzz/corpus/$target" \
    >"fuzz-$target.log" 2>&1) || rc=$?
  if [ "$rc" -ne 0 ]; then
    tail -n 60 "build-fuzz/fuzz-$target.log"
    echo "fuzz: $target failed (exit $rc); log and crash input in build-fuzz/" >&2
    exit 1
  fi
  grep -E "^(Done|stat::(number_of_executed_units|new_units_added|peak_rss_mb))" \
    "build-fuzz/fuzz-$target.log"
done
echo "fuzz: all targets ran ${seconds} s without a finding"
