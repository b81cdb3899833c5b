#!/bin/bash
# The plugin as a user meets it: gst-inspect-1.0 explains the element, and gst-launch-1.0 runs
# the README's file-to-annotated-MP4 pipeline (checked with ffprobe, one message per frame);
# caps it cannot take and a bad config end the pipeline with an error, not a crash.
set -uo pipefail
export GST_PLUGIN_PATH=$1
clip=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export GST_REGISTRY=$work/registry.bin GST_REGISTRY_FORK=no
fail() { echo "FAIL: $*"; exit 1; }

inspect=$(env ${DOCKRING_GST_TOOL_ENV:-} gst-inspect-1.0 dockringdetect 2>&1) || fail "gst-inspect-1.0 dockringdetect: $inspect"
for want in "Docking ring detection" "mode" "config" "track" "draw" "camera" "ring-radius" \
  "GRAY8" "I420"; do
  grep -q -- "$want" <<<"$inspect" || fail "gst-inspect-1.0 does not mention $want"
done

env ${DOCKRING_GST_TOOL_ENV:-} gst-launch-1.0 -m filesrc location="$clip" ! qtdemux ! avdec_h264 ! videoconvert ! \
  dockringdetect ! videoconvert ! x264enc ! mp4mux ! filesink location="$work/out.mp4" \
  >"$work/launch.log" 2>&1 || { tail -5 "$work/launch.log"; fail "the file pipeline"; }
frames=$(ffprobe -v quiet -count_frames -select_streams v:0 -show_entries stream=nb_read_frames \
  -of csv=p=0 "$work/out.mp4")
[ "$frames" = 180 ] || fail "the annotated MP4 has '$frames' frames, not 180"
messages=$(grep -c 'element "dockringdetect0" (element): dockring, frame=' "$work/launch.log")
[ "$messages" = 180 ] || fail "$messages dockring messages, not 180"
found=$(grep 'dockring, frame=' "$work/launch.log" | grep -c 'ellipses=(structure)< "ellipse')
[ "$found" -ge 150 ] || fail "the ring in only $found of 180 frames"

out=$(env ${DOCKRING_GST_TOOL_ENV:-} gst-launch-1.0 videotestsrc num-buffers=3 ! video/x-raw,format=RGB16 ! dockringdetect ! \
  fakesink 2>&1) && fail "RGB16 caps were accepted"
grep -qi "not-negotiated\|not negotiated\|can.t handle caps" <<<"$out" || fail "RGB16: $out"
out=$(env ${DOCKRING_GST_TOOL_ENV:-} gst-launch-1.0 videotestsrc num-buffers=3 ! dockringdetect config=/no/such.json ! \
  fakesink 2>&1) && fail "a missing config file was accepted"
grep -q "/no/such.json" <<<"$out" || fail "the missing config's error: $out"
echo "gst-inspect explains dockringdetect; 180 frames annotated through gst-launch ($found with the ring); bad caps and config refused"
