#!/usr/bin/env bash
# A Slurm job array for a trike batch: task I of N runs shard I/N (the runs
# whose index mod N = I) into its own directory; join them afterwards with
#   trike batch --merge OUT/shard-* --out OUT/merged
#
# Submit from the repository root (paths below are relative to it), e.g.
#   mkdir -p out/logs
#   sbatch --array=0-15 tools/slurm_array.sh out --sweep sweeps/headings.toml scenes/fig5_1b.toml
# Every array task gets the same arguments: the output root first, then the
# inputs of `trike batch` (scene files, --sweep FILE, --plants ...). N is the
# array's size: keep --array=0-(N-1) and SHARDS (below, or exported) equal,
# or leave SHARDS unset to take it from SLURM_ARRAY_TASK_COUNT.
# A task that was killed (time limit, preemption) can be requeued or
# resubmitted as it is: --resume skips the runs it had completed.
#
#SBATCH --job-name=trike-batch
#SBATCH --array=0-15
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --output=out/logs/trike-batch-%A_%a.log
set -euo pipefail

if [ $# -lt 2 ]; then
  sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
out_root="$1"; shift
: "${SLURM_ARRAY_TASK_ID:?run this under sbatch --array (SLURM_ARRAY_TASK_ID is not set)}"
shards="${SHARDS:-${SLURM_ARRAY_TASK_COUNT:?set SHARDS to the array size}}"
trike="${TRIKE:-build/src/cli/trike}"
jobs="${SLURM_CPUS_PER_TASK:-1}"

# "--shard N" takes this task's index I from SLURM_ARRAY_TASK_ID.
exec "$trike" batch "$@" --shard "$shards" --jobs "$jobs" --resume --quiet \
  --out "$out_root/shard-$(printf '%04d' "$SLURM_ARRAY_TASK_ID")"
