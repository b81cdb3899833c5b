#!/bin/bash
# Throughput of `dockring annotate` on an archive of 1280x720 H.264 files, with 1 and 2 jobs:
# frames per second over the whole archive and that as a multiple of real time (the files are
# 30 fps), the median of REPS runs each, jobs alternating so that load drifts hit both alike.
#   bench/annotate_throughput.sh [FILES=4] [FRAMES=300] [REPS=3] [BUILD=build]
set -euo pipefail
files=${1:-4} frames=${2:-300} reps=${3:-3} build=${4:-build}
dockring=$(cd "$build" && pwd)/dockring
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
videos=()
for i in $(seq 1 "$files"); do
  "$dockring" synth --out "$work/s$i" --frames "$frames" --negatives 20 --size 1280x720 \
    --seed "$i" --mp4 "$work/clip$i.mp4" >/dev/null
  rm -rf "$work/s$i"
  videos+=("$work/clip$i.mp4")
done
total=$((files * frames))
declare -A seconds
for r in $(seq 1 "$reps"); do
  for jobs in 1 2; do
    rm -rf "$work/out"
    start=$(date +%s.%N)
    "$dockring" annotate --no-progress --jobs "$jobs" --out "$work/out" "${videos[@]}" >/dev/null 2>&1
    end=$(date +%s.%N)
    seconds[$jobs]+="$(awk -v a="$start" -v b="$end" 'BEGIN {printf "%.2f", b - a}') "
  done
done
median() { tr ' ' '\n' | grep . | sort -g | awk '{v[NR]=$1} END {print (NR%2 ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2)}'; }
echo "annotate: $files files of $frames frames at 1280x720 (30 fps), $reps runs each, $(nproc) cores"
echo "| jobs | median s | frames/s | x real time | runs (s) |"
echo "|---|---|---|---|---|"
for jobs in 1 2; do
  m=$(echo "${seconds[$jobs]}" | median)
  awk -v j="$jobs" -v m="$m" -v n="$total" -v runs="${seconds[$jobs]}" \
    'BEGIN {printf "| %d | %.2f | %.1f | %.2fx | %s|\n", j, m, n / m, n / m / 30, runs}'
  [ "$jobs" = 1 ] && one=$m
done
awk -v a="$one" -v b="$m" 'BEGIN {printf "2 jobs / 1 job: %.2fx the throughput\n", a / b}'
