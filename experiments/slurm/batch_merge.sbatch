#!/bin/bash
# Merges the shards of a sweep and writes the report, after the array job:
#
#   sbatch --dependency=afterany:ARRAY_JOB_ID experiments/slurm/batch_merge.sbatch OUT_DIR
#
# OUT_DIR/merged/results.csv is the file an unsharded batch would give. `aerowrench merge` names
# on stderr (this job's output) each shard that lacks rows or has rows of failed processes
# (timeout, crashed_process, error): the tasks to submit again (README.md here). Exit code 1 when
# a shard is missing or unfinished (no report then), 2 when the shards are not of one sweep.
#SBATCH --job-name=aerowrench-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=00:30:00
#SBATCH --output=aerowrench-merge-%j.out
set -euo pipefail

if [ $# -ne 1 ]; then
  echo "usage: sbatch $0 OUT_DIR" >&2
  exit 2
fi
out=$1
aerowrench=${AEROWRENCH:-aerowrench}
"$aerowrench" merge "$out"/shard_* --out "$out/merged"
"$aerowrench" report "$out/merged"
