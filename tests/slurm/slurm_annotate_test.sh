#!/bin/bash
# contrib/slurm/annotate.sbatch on a real one-node Slurm started here: a 3-task array over a few
# small videos, its shards' summaries merged, and the outputs checked against a plain local
# `annotate` of the same videos. Exits 77 (ctest: skipped) with the reason when Slurm is not
# installed or cannot be started on this machine.
set -uo pipefail
dockring=$1
sbatch_script=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/one_node_slurm.sh"
if reason=$(slurm_missing); then
  echo "SKIPPED: $reason"
  exit 77
fi
work=$(mktemp -d)
trap 'slurm_stop; rm -rf "$work"' EXIT
if ! slurm_start "$work/slurm"; then
  echo "SKIPPED: Slurm cannot be started here: $SLURM_START_ERROR"
  exit 77
fi
fail() { echo "FAIL: $*"; exit 1; }

mkdir -p "$work/archive"
videos=()
for i in 0 1 2 3 4; do
  "$dockring" run --quiet --source "synth:seed=$((i + 1)),frames=$((20 + 3 * i))" --fps 300 \
    --size 320x240 --sink "mp4:$work/archive/cam$i.mp4" >/dev/null 2>&1 || fail "making cam$i.mp4"
  videos+=("$work/archive/cam$i.mp4")
done

"$dockring" annotate --no-progress --jobs 1 --out "$work/local" "${videos[@]}" >/dev/null 2>&1 ||
  fail "the local annotate"

cd "$work"
job=$(DOCKRING=$dockring sbatch --parsable --wait --array=0-2 --cpus-per-task=1 \
  "$sbatch_script" "$work/cluster" "${videos[@]}") || {
  cat "$work"/dockring-annotate-*.log 2>/dev/null
  fail "sbatch --wait: the array did not finish well"
}
echo "job $job done: $(ls "$work"/dockring-annotate-*.log | wc -l) task logs"
"$dockring" annotate-merge "$work"/cluster/annotate-summary-{0,1,2}-of-3.json \
  --out "$work/cluster/annotate-summary.json" >/dev/null || fail "annotate-merge"

# Every video once in the merged summary, with the local run's frames, found share and result.
columns() { cut -d, -f1-3,7 "$1"; }
[ "$(columns "$work/cluster/annotate-summary.csv")" = "$(columns "$work/local/annotate-summary.csv")" ] || {
  diff <(columns "$work/local/annotate-summary.csv") <(columns "$work/cluster/annotate-summary.csv")
  fail "the merged summary differs from the local run's"
}
# The same detections, frame by frame, once the wall-clock fields are taken out.
untimed() {
  sed -E 's/"t_capture":[^,]*,"t_done":[^,]*,"latency_ms":[^,]*,//; s/,"ms":\{[^}]*\}//' "$1"
}
for v in "${videos[@]}"; do
  stem=$(basename "$v" .mp4)
  [ -s "$work/cluster/$stem.annotated.mp4" ] || fail "no $stem.annotated.mp4 from the cluster"
  [ "$(untimed "$work/cluster/$stem.jsonl")" = "$(untimed "$work/local/$stem.jsonl")" ] ||
    fail "$stem.jsonl differs between the cluster and the local run"
done
echo "Slurm array of 3 shards over ${#videos[@]} videos: merged outputs equal the local run"
