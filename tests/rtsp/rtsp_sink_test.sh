#!/bin/bash
# `dockring run --sink rtsp://` as an operator meets it, on loopback: clients without the login
# are refused, a client with it reads the stream (frames within 5 % of those sent), a client
# killed or stalled mid-stream leaves the run going at its rate with the frames counted, and a
# port in use, a missing or world-readable login file are clear errors.
# Usage: rtsp_sink_test.sh DOCKRING_BINARY
set -uo pipefail
dockring=$1
work=$(mktemp -d)
pids=()
trap 'for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done; rm -rf "$work"' EXIT
export GST_REGISTRY=$work/registry.bin GST_REGISTRY_FORK=no
fail() { echo "FAIL: $*"; exit 1; }
cd "$work" || exit 1
printf 'operator:s3cret\n' > login && chmod 600 login
# The registry scanned once up front, not while a client should be connecting.
env ${DOCKRING_GST_TOOL_ENV:-} gst-inspect-1.0 rtspsrc > /dev/null 2>&1 || fail "no rtspsrc"

# Starts a run of $1 frames serving rtsp://127.0.0.1:0/ring in the background; sets url and run_pid.
start_run() {
  "$dockring" run --source "synth:frames=$1" --size 320x240 --sink rtsp://127.0.0.1:0/ring \
    --rtsp-auth login --detections "$2.jsonl" > "$2.out" 2> "$2.err" &
  run_pid=$!
  pids+=("$run_pid")
  for _ in $(seq 100); do
    url=$(grep -o 'rtsp://127.0.0.1:[0-9]*/ring' "$2.err" 2>/dev/null | head -1)
    [ -n "$url" ] && return 0
    sleep 0.1
  done
  cat "$2.err"
  fail "the run did not say where it serves"
}
# A client that logs in and counts the decoded frames until the stream ends; RTP over TCP
# unless a second argument names the lower transport. Frames are counted over UDP:
# gst-rtsp-server 1.22.0 now and then stalls an RTP-over-TCP client after its first packet
# (here 3 in 53 runs under load, docs/gstreamer.md), which would fail the count for a reason
# outside this project. The stalled and killed clients below stay on TCP, where a client's
# back-pressure is what they test.
watch() {  # watch NAME [tcp|udp]
  # env execs the tool: $! is the client itself, for the signals below.
  env ${DOCKRING_GST_TOOL_ENV:-} gst-launch-1.0 rtspsrc location="$url" user-id=operator \
    user-pw=s3cret protocols="${2:-tcp}" latency=0 ! rtph264depay ! avdec_h264 ! \
    fakesink silent=false -v > "$1.log" 2>&1 &
  pids+=("$!")
}
frames_seen() { grep -c 'fakesink0:sink) (' "$1.log"; }
# What a client said besides its frames (its RTSP steps, errors): for a failure's message.
client_story() { grep -v 'fakesink0' "$1.log" | grep -E 'Progress|ERROR|WARN|error' | tail -8; }
summary_field() {  # summary_field RUN WORDS: the number before WORDS on the run's rtsp output line
  grep '^output: rtsp://' "$1.out" | grep -o "[0-9]* $2" | grep -o '^[0-9]*'
}

# 1. Logins: none and a wrong one refused, the right one reads every frame sent; a second
#    client killed mid-stream leaves the run and the first client going. Returns 2, having
#    checked the logins and the run, when the stream took almost no frame: the gst-rtsp-server
#    1.22.0 stall of docs/gstreamer.md (the server takes a client's first packets and no more,
#    every later frame "dropped (slow client)"), seen under ASan on UDP too. The caller tries
#    once more then; a second stall fails.
logins_case() {  # logins_case NAME
  start_run 240 "$1"
  out=$(timeout 10 ffprobe -v error -rtsp_transport tcp "$url" 2>&1) && fail "no login was let in"
  grep -q 401 <<<"$out" || fail "no login: $out"
  out=$(timeout 10 ffprobe -v error -rtsp_transport tcp "rtsp://operator:wrong@${url#rtsp://}" 2>&1) &&
    fail "a wrong password was let in"
  grep -q 401 <<<"$out" || fail "wrong password: $out"
  watch "$1.a" udp
  sleep 1
  watch "$1.b" udp  # on TCP, its stall could hold up the one stream both clients share
  b_pid=$!
  sleep 2
  kill -9 "$b_pid"
  wait "$run_pid" || fail "the run failed after a client was killed: $(tail -3 "$1.err")"
  sleep 1
  lines=$(wc -l < "$1.jsonl")
  [ "$lines" = 240 ] || fail "$lines detections lines, not 240, with a client killed"
  sent=$(summary_field "$1" "frames sent")
  slow=$(summary_field "$1" "dropped (slow client)")
  if [ -n "$sent" ] && [ "$sent" -le 10 ] && [ "${slow:-0}" -ge 100 ]; then
    echo "stream stalled after $sent frames ($(grep '^output: rtsp' "$1.out"))"
    return 2
  fi
  seen=$(frames_seen "$1.a")
  [ -n "$sent" ] && [ "$sent" -gt 100 ] ||
    fail "frames sent: '$sent' ($(cat "$1.out")); client a: $(client_story "$1.a")"
  [ $((seen * 100)) -ge $((sent * 95)) ] && [ $((seen * 100)) -le $((sent * 105)) ] ||
    fail "the client saw $seen frames of $sent sent; client a: $(client_story "$1.a")"
  clients=$(summary_field "$1" clients)
  [ "$clients" -ge 2 ] || fail "clients counted: '$clients'"
}
logins_case one || {
  [ $? = 2 ] || exit 1
  echo "the logins case once more"
  logins_case one_again || fail "the stream stalled twice: $(grep '^output: rtsp' one_again.out)"
}

# 2. A client stopped (SIGSTOP) for 3 s, then let go on: the run keeps its rate and every frame.
#    A client killed: the frames after it count as watched by none.
start_run 240 two
watch c
c_pid=$!
sleep 1
kill -STOP "$c_pid"
sleep 3
kill -CONT "$c_pid"
sleep 0.5
watch d
d_pid=$!
sleep 1.5
kill -9 "$d_pid"
wait "$run_pid" || fail "the run failed with a stalled client: $(tail -3 two.err)"
lines=$(wc -l < two.jsonl)
[ "$lines" = 240 ] || fail "$lines detections lines, not 240, with a stalled client"
grep -q "240 processed" two.out || fail "frames lost with a stalled client: $(cat two.out)"
# A detector held up by the client would show as a frame waiting seconds for its result.
worst=$(grep -o '"latency_ms":[0-9.]*' two.jsonl | cut -d: -f2 | sort -n | tail -1)
[ "${worst%.*}" -lt 1000 ] || fail "a frame waited $worst ms with a stalled client"
kill -9 "$c_pid" 2>/dev/null
echo "stalled client, then one killed: $(grep '^output: rtsp' two.out)"

# 3. One client killed 2 s into 5 s: the frames after it are counted as watched by none.
start_run 150 three
watch e
e_pid=$!
sleep 2
kill -9 "$e_pid"
wait "$run_pid" || fail "the run failed after its client was killed: $(tail -3 three.err)"
none=$(summary_field three "with no client")
[ "$none" -ge 60 ] || fail "the frames after the client was killed were not counted: $(cat three.out)"

# 4. Bad set-ups: each a one-line error, a non-zero exit, no stream.
"$dockring" run --source synth:frames=5 --sink rtsp://127.0.0.1:0/ring > /dev/null 2> e1 &&
  fail "an rtsp sink started without --rtsp-auth"
grep -q -- "--rtsp-auth" e1 || fail "no login file: $(cat e1)"
chmod 644 login
"$dockring" run --source synth:frames=5 --sink rtsp://127.0.0.1:0/ring --rtsp-auth login \
  > /dev/null 2> e2 && fail "a login file others may read was accepted"
grep -q "chmod 600" e2 || fail "readable login file: $(cat e2)"
chmod 600 login
start_run 150 four
port=${url#rtsp://127.0.0.1:}
port=${port%/ring}
"$dockring" run --source synth:frames=5 --sink "rtsp://127.0.0.1:$port/ring" --rtsp-auth login \
  > /dev/null 2> e3 && fail "a port in use was bound"
grep -q "cannot listen on 127.0.0.1:$port" e3 || fail "port in use: $(cat e3)"
kill -INT "$run_pid"
wait "$run_pid"
echo "rtsp: no login and a wrong one refused; a client saw $seen of $sent frames; killed and stalled clients counted; bad set-ups refused"
