#!/bin/bash
# What the window's panel costs: the window's median frame time (texture upload, the panel,
# the swap; the pacing wait not counted) at 1280x720, with the panel and with --no-panel, on the
# same clip. REPS runs each, alternating, medians of the runs' medians. Starts Xvfb when no
# DISPLAY is set (then OpenGL is Mesa's llvmpipe, on the CPU).
#   bench/window_frame_time.sh [VIDEO=recordings/approach.mp4] [REPS=5] [BUILD=build]
set -euo pipefail
video=$(realpath "${1:-recordings/approach.mp4}") reps=${2:-5} build=$(realpath "${3:-build}")
work=$(mktemp -d)
xvfb=""
cleanup() { [ -n "$xvfb" ] && kill "$xvfb" 2>/dev/null; rm -rf "$work"; }
trap cleanup EXIT
if [ -z "${DISPLAY:-}" ]; then
  export DISPLAY=:$((150 + $$ % 50))
  Xvfb "$DISPLAY" -screen 0 1280x800x24 -nolisten tcp >/dev/null 2>&1 &
  xvfb=$!
  sleep 1
fi
median() { tr ' ' '\n' | grep . | sort -g | awk '{v[NR]=$1} END {print (NR%2 ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2)}'; }
drawMs() { # the median the run's summary gives: "output: window (N frames drawn, median X ms each)"
  "$build/dockring" run --quiet --source "file:$video" --sink window "$@" >"$work/out.txt" 2>&1
  sed -n 's/.*frames drawn, median \([0-9.]*\) ms each.*/\1/p' "$work/out.txt"
}
with="" without=""
for r in $(seq 1 "$reps"); do
  with+="$(drawMs) "
  without+="$(drawMs --no-panel) "
done
w=$(echo "$with" | median) wo=$(echo "$without" | median)
frames=$(grep -o '[0-9]* frames drawn' "$work/out.txt" | cut -d' ' -f1)
echo "$(basename "$video"): $frames frames a run, window 1280x720, $reps runs each, medians, display $DISPLAY"
echo "| window | median frame time (ms) |"
echo "|---|---|"
echo "| with the panel | $w |"
echo "| --no-panel | $wo |"
awk -v w="$w" -v wo="$wo" 'BEGIN {printf "the panel adds %.3f ms a frame (x%.2f)\n", w - wo, w / wo}'
