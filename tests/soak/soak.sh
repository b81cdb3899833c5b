#!/usr/bin/env bash
# Soak: the live simulator through the detector, the window (Xvfb when there is no display), an
# MP4 and the detections file for a while, then that MP4 back through a file-mode run. Prints
# memory growth after warm-up, fps, drops; fails when memory grows by 5 MB or more after
# warm-up, when file mode drops a frame, or when an output is not whole.
#   tests/soak/soak.sh [SECONDS=600] [BUILD_DIR=build]
set -euo pipefail
seconds=${1:-600}
build=${2:-build}
dockring="$build/dockring"
out=$(mktemp -d /tmp/dockring_soak.XXXX)
xvfb_pid=""
cleanup() { [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true; }
trap cleanup EXIT

if [ -z "${DISPLAY:-}" ]; then
  display=":$((150 + $$ % 100))"
  Xvfb "$display" -screen 0 1280x800x24 -nolisten tcp >/dev/null 2>&1 &
  xvfb_pid=$!
  sleep 1
  export DISPLAY="$display"
fi

echo "soak: ${seconds}s of synth:loop 640x480 -> window + mp4 + detections, in $out"
"$dockring" run --source synth:loop --size 640x480 --sink window --sink "mp4:$out/live.mp4" \
  --detections "$out/live.jsonl" --duration "$seconds" >"$out/live.out" 2>"$out/live.err" &
pid=$!
: >"$out/rss.txt"
while kill -0 "$pid" 2>/dev/null; do
  rss=$(awk '/VmRSS/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
  [ -n "$rss" ] && echo "$(date +%s) $rss" >>"$out/rss.txt"
  sleep 5
done
wait "$pid" || { echo "soak: the live run failed:"; tail -3 "$out/live.err"; exit 1; }

# Memory: the first fifth (at least 30 s) is warm-up; growth is the largest RSS after it minus
# the RSS at its end.
read -r warm_rss peak_rss samples < <(awk -v secs="$seconds" '
  NR == 1 { t0 = $1 }
  { t = $1 - t0; warm = (secs / 5 > 30 ? secs / 5 : 30) }
  t <= warm { w = $2 }
  t > warm { if ($2 > p) p = $2 }
  END { if (p == 0) p = w; print w, p, NR }' "$out/rss.txt")
growth=$((peak_rss - warm_rss))
fps=$(grep -o '[0-9.]* fps processed' "$out/live.err" | awk '{print $1}' | sort -n |
  awk '{v[NR] = $1} END {if (NR) printf "min %.1f, median %.1f, max %.1f", v[1], v[int((NR + 1) / 2)], v[NR]}')
lines=$(wc -l <"$out/live.jsonl")
frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames \
  -of csv=p=0 "$out/live.mp4")
echo "live: $lines frames processed, MP4 holds $frames; fps processed per second: $fps"
echo "live: $(grep "frames in" "$out/live.out" | sed 's/^[^ ]* //')"
echo "memory: RSS $((warm_rss / 1024)) MB after warm-up, peak after it $((peak_rss / 1024)) MB, growth ${growth} kB ($samples samples)"

echo "file mode: the live MP4 back through the detector"
"$dockring" run --quiet --source "file:$out/live.mp4" --sink "mp4:$out/file.mp4" \
  --detections "$out/file.jsonl" >"$out/file.out" 2>"$out/file.err"
file_lines=$(wc -l <"$out/file.jsonl")
file_drops=$(tail -1 "$out/file.jsonl" | grep -o '"dropped_pipeline":[0-9]*' | cut -d: -f2)
echo "file: $(head -1 "$out/file.out")"

status=0
[ "$growth" -lt 5120 ] || { echo "FAIL: memory grew ${growth} kB after warm-up"; status=1; }
[ "$frames" = "$lines" ] || { echo "FAIL: the MP4 has $frames frames, the detections $lines lines"; status=1; }
[ "$file_lines" = "$frames" ] || { echo "FAIL: file mode processed $file_lines of $frames frames"; status=1; }
[ "${file_drops:-1}" = "0" ] || { echo "FAIL: file mode dropped ${file_drops} frames"; status=1; }
[ $status -eq 0 ] && echo "soak passed" && rm -rf "$out"
exit $status
