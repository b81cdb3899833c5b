#!/bin/bash
# A Slurm job array that annotates an archive: task K of N annotates shard K/N of the sorted
# inputs, into one shared output folder, with --resume (a requeued or rerun task redoes only
# what it did not finish). Task ids must run 0..N-1.
#
#   sbatch --array=0-7 contrib/slurm/annotate.sbatch OUT_DIR VIDEO...
#   # when every task is done (or: sbatch --dependency=afterok:JOBID --wrap "dockring ..."):
#   dockring annotate-merge OUT_DIR/annotate-summary-*-of-8.json --out OUT_DIR/annotate-summary.json
#
# DOCKRING names the binary when it is not `dockring` on PATH; extra annotate flags (--config,
# --camera, --ring-radius, --no-track) go in DOCKRING_ANNOTATE_FLAGS.
#SBATCH --job-name=dockring-annotate
#SBATCH --cpus-per-task=2
#SBATCH --output=dockring-annotate-%A_%a.log
set -euo pipefail
if [ $# -lt 2 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=0-(N-1) $0 OUT_DIR VIDEO..." >&2
  exit 2
fi
out=$1
shift
# shellcheck disable=SC2086  # the extra flags are words
exec "${DOCKRING:-dockring}" annotate --no-progress --resume \
  --jobs "${SLURM_CPUS_PER_TASK:-0}" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  ${DOCKRING_ANNOTATE_FLAGS:-} --out "$out" "$@"
