#!/bin/bash
# What dockringdetect costs a GStreamer pipeline per frame, beside `dockring run` on the same
# file: wall time of the pipeline with and without the element (decode to BGR, fakesink), the
# element's share (the difference), and the detector's own mean ms.total on both sides.
# REPS runs each, alternating, medians.
#   bench/gst_element_cost.sh [VIDEO=recordings/approach.mp4] [REPS=5] [BUILD=build]
set -euo pipefail
video=$(realpath "${1:-recordings/approach.mp4}") reps=${2:-5} build=$(realpath "${3:-build}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export GST_PLUGIN_PATH=$build/gst GST_REGISTRY=$work/registry.bin
frames=$(ffprobe -v quiet -count_frames -select_streams v:0 -show_entries stream=nb_read_frames \
  -of csv=p=0 "$video")
decode="filesrc location=$video ! qtdemux ! avdec_h264 ! videoconvert ! video/x-raw,format=BGR"
seconds() { local s e; s=$(date +%s.%N); "$@" >"$work/last.txt" 2>&1; e=$(date +%s.%N)
  awk -v a="$s" -v b="$e" 'BEGIN {printf "%.4f", b - a}'; }
median() { tr ' ' '\n' | grep . | sort -g | awk '{v[NR]=$1} END {print (NR%2 ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2)}'; }
bare="" element="" run="" gstMs="" runMs=""
for r in $(seq 1 "$reps"); do
  # shellcheck disable=SC2086  # the pipeline description is words
  bare+="$(seconds gst-launch-1.0 -q $decode ! fakesink) "
  # shellcheck disable=SC2086
  element+="$(seconds gst-launch-1.0 -m $decode ! dockringdetect draw=false ! fakesink) "
  gstMs+="$(grep -o 'total\\=\\(double\\)[0-9.]*' "$work/last.txt" | sed 's/.*)//' |
    awk '{s += $1} END {printf "%.3f", s / NR}') "
  run+="$(seconds "$build/dockring" run --quiet --source "file:$video" --sink none \
    --detections "$work/run.jsonl") "
  runMs+="$(grep -o '"total":[0-9.]*' "$work/run.jsonl" | sed 's/.*://' |
    awk '{s += $1} END {printf "%.3f", s / NR}') "
done
b=$(echo "$bare" | median) e=$(echo "$element" | median) u=$(echo "$run" | median)
echo "$(basename "$video"): $frames frames, $reps runs each, medians, $(nproc) cores"
awk -v b="$b" -v e="$e" -v u="$u" -v n="$frames" -v gm="$(echo "$gstMs" | median)" \
  -v rm="$(echo "$runMs" | median)" 'BEGIN {
  printf "| pipeline | ms per frame (wall) | detector ms.total, mean |\n|---|---|---|\n"
  printf "| gst-launch: decode to BGR ! fakesink | %.3f | |\n", 1000 * b / n
  printf "| gst-launch: the same with dockringdetect | %.3f | %.3f |\n", 1000 * e / n, gm
  printf "| dockring run --source file: --sink none | %.3f | %.3f |\n", 1000 * u / n, rm
  printf "the element adds %.3f ms a frame to the pipeline\n", 1000 * (e - b) / n }'
