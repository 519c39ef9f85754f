#!/bin/bash
# One shard of a sweep per Slurm array task (docs/batch.md, README.md here).
#
#   sbatch --array=1-N experiments/slurm/batch_array.sbatch SWEEP.yaml OUT_DIR
#   SHARDS=N sbatch --array=I,J experiments/slurm/batch_array.sbatch SWEEP.yaml OUT_DIR   (again)
#
# Task I of N runs `aerowrench batch SWEEP --out OUT_DIR/shard_I --shard I/N` with one job per
# CPU of the task (JOBS overrides it). N is SHARDS, else the array's task count. A task whose
# shard directory already holds a batch (a resubmitted or re-queued task) resumes it with
# --retry failed: nothing that finished runs again, but the runs whose process failed (stopped by
# a time limit or cancel, crashed, timed out) do. AEROWRENCH is the binary (default: aerowrench
# on PATH); sbatch passes the environment of the submitting shell on.
#SBATCH --job-name=aerowrench-batch
#SBATCH --cpus-per-task=4
#SBATCH --mem-per-cpu=500M
#SBATCH --time=04:00:00
#SBATCH --requeue
#SBATCH --output=aerowrench-batch-%A_%a.out
set -euo pipefail

if [ $# -ne 2 ]; then
  echo "usage: sbatch --array=1-N $0 SWEEP.yaml OUT_DIR" >&2
  exit 2
fi
sweep=$1
out=$2
index=${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=1-N}
count=${SHARDS:-${SLURM_ARRAY_TASK_COUNT:?}}
aerowrench=${AEROWRENCH:-aerowrench}
jobs=${JOBS:-${SLURM_CPUS_PER_TASK:-1}}

shard_dir="$out/shard_$index"
resume=()
if [ -f "$shard_dir/batch.json" ]; then
  resume=(--resume --retry failed)
fi
echo "aerowrench-batch: task $index of $count (job ${SLURM_JOB_ID:-?}, restart" \
  "${SLURM_RESTART_COUNT:-0}) on $(hostname -s), ${SLURM_CPUS_PER_TASK:-?} CPUs, $jobs jobs"
exec "$aerowrench" batch "$sweep" --out "$shard_dir" --shard "$index/$count" --jobs "$jobs" \
  "${resume[@]}"
