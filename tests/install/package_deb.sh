#!/bin/bash
# Builds the .deb with CPack into a temporary folder and checks what dpkg-deb says of it: the
# runtime dependencies (from dpkg-shlibdeps) and the files a user needs.
set -euo pipefail
build=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$build" && cpack -G DEB -B "$work" >"$work/cpack.log" 2>&1) || {
  echo "FAIL: cpack"; cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/dockring_*.deb)
info=$(dpkg-deb --info "$deb")
echo "$info"
depends=$(echo "$info" | sed -n 's/^ Depends: //p')
for lib in libopencv-core libopencv-videoio libavformat libavcodec libglfw3 libc6 libgstreamer1.0-0 \
  libgstreamer-plugins-base1.0-0; do
  grep -q "$lib" <<<"$depends" || { echo "FAIL: Depends lacks $lib"; exit 1; }
done
contents=$(dpkg-deb --contents "$deb")
for f in ./usr/bin/dockring ./usr/share/dockring/approach.mp4 ./usr/share/doc/dockring/README.md \
  "./usr/lib/$(gcc -print-multiarch)/gstreamer-1.0/libgstdockring.so"; do
  grep -q " $f\$" <<<"$contents" || { echo "FAIL: the package lacks $f"; exit 1; }
done
echo "built $(basename "$deb")"
