#!/bin/bash
# Installs the build into a fresh prefix, runs the installed `dockring` (the default demo) from
# another folder, and checks: the clip came from the prefix, the outputs are in the working
# folder and whole, and nothing was written into the prefix.
set -euo pipefail
build=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
plugin=$(cd "$prefix" && find lib -path "*/gstreamer-1.0/libgstdockring.so" | head -n 1)
for f in bin/dockring share/dockring/approach.mp4 share/doc/dockring/README.md "${plugin:-lib/.../gstreamer-1.0/libgstdockring.so}"; do
  [ -e "$prefix/$f" ] || { echo "FAIL: the install lacks $f"; exit 1; }
done
before=$(find "$prefix" -printf '%p %s %T@\n' | sort)
mkdir "$work/elsewhere"
cd "$work/elsewhere"
env -u DISPLAY "$prefix/bin/dockring" >out.txt 2>err.txt || {
  echo "FAIL: the installed dockring exited non-zero"; cat out.txt err.txt; exit 1; }
grep -q "file:$prefix/share/dockring/approach.mp4" err.txt || {
  echo "FAIL: the demo did not play the installed clip"; cat err.txt; exit 1; }
frames=$(ffprobe -v quiet -count_frames -select_streams v:0 -show_entries stream=nb_read_frames \
  -of csv=p=0 approach.annotated.mp4)
[ "$frames" = 180 ] || { echo "FAIL: approach.annotated.mp4 has '$frames' frames, not 180"; exit 1; }
[ "$(wc -l <approach.detections.jsonl)" = 180 ] || {
  echo "FAIL: approach.detections.jsonl is not 180 lines"; exit 1; }
after=$(find "$prefix" -printf '%p %s %T@\n' | sort)
[ "$before" = "$after" ] || { echo "FAIL: the run wrote into the prefix"; diff <(echo "$before") <(echo "$after"); exit 1; }
# The installed plugin loads from its folder.
GST_PLUGIN_PATH=$(dirname "$prefix/$plugin") GST_REGISTRY=$work/registry.bin GST_REGISTRY_FORK=no \
  env ${DOCKRING_GST_TOOL_ENV:-} gst-inspect-1.0 dockringdetect >"$work/inspect.txt" 2>&1 || {
  echo "FAIL: gst-inspect-1.0 does not load the installed plugin"; cat "$work/inspect.txt"; exit 1; }
echo "installed into $prefix; the demo ran from $work/elsewhere: 180 frames out, prefix untouched"
