#!/bin/bash
# Makes the README's picture of the window: the bundled approach clip played in the window
# under a private Xvfb, paused (space) a few seconds in, the window grabbed with ImageMagick.
#   docs/window_screenshot.sh [OUT=docs/window.png] [SECONDS=4] [BUILD=build]
set -euo pipefail
out=${1:-docs/window.png} wait=${2:-4} build=$(realpath "${3:-build}")
work=$(mktemp -d)
display=:$((200 + $$ % 50))
Xvfb "$display" -screen 0 1280x720x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill "$xvfb" 2>/dev/null; rm -rf "$work"' EXIT
sleep 1
export DISPLAY=$display
"$build/dockring" run --quiet --source file:recordings/approach.mp4 --sink window \
  --detections "$work/d.jsonl" >"$work/out.txt" 2>&1 &
run=$!
sleep "$wait"
xdotool search --name '^dockring' key space
sleep 0.5
window=$(xdotool search --name '^dockring' | head -1)
import -window "$window" -colors 256 "$out"
xdotool search --name '^dockring' key q
wait "$run"
echo "$out: frame $(($(wc -l <"$work/d.jsonl") - 1)) of recordings/approach.mp4, paused"
