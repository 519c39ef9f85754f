#!/bin/bash
# Submits a sweep as an array of shards and the merge that waits for them (README.md here):
#
#   experiments/slurm/submit.sh [SBATCH_OPTION]... SWEEP.yaml OUT_DIR SHARDS [TASKS]
#
# SHARDS is the number of shards N; TASKS the array's task ids (default 1-N; e.g. 3 or 2,5 to run
# those shards again: they resume). The SBATCH_OPTIONs (--partition=..., --account=...,
# --cpus-per-task=..., --time=...) go to both jobs, before the scripts' #SBATCH lines. Prints
# `array job ID` and `merge job ID` on stdout. Exit code 2 for bad arguments, sbatch's otherwise.
set -euo pipefail

usage() {
  echo "usage: $0 [SBATCH_OPTION]... SWEEP.yaml OUT_DIR SHARDS [TASKS]" >&2
  echo "submit: $*" >&2
  exit 2
}
options=()
while [ $# -gt 0 ] && [[ $1 == -* ]]; do
  if [ "$1" = -- ]; then
    shift
    break
  fi
  options+=("$1")
  shift
done
[ $# -eq 3 ] || [ $# -eq 4 ] || usage "expected SWEEP.yaml OUT_DIR SHARDS [TASKS], got $# arguments"
sweep=$1
out=$2
shards=$3
tasks=${4:-1-$shards}
[ -f "$sweep" ] || usage "sweep '$sweep' is not a file"
[[ $shards =~ ^[1-9][0-9]*$ ]] || usage "SHARDS '$shards' is not a count >= 1"
[[ $tasks =~ ^[0-9,-]+$ ]] || usage "TASKS '$tasks' is not a list of task ids such as 1-$shards or 3,5"
for id in $(echo "$tasks" | tr ',-' '  '); do
  ((id >= 1 && id <= shards)) || usage "task id $id of '$tasks' is not in 1..$shards"
done

here=$(cd "$(dirname "$0")" && pwd)
sweep=$(realpath "$sweep")
mkdir -p "$out"
out=$(realpath "$out")
array=$(SHARDS=$shards sbatch --parsable "${options[@]}" --array="$tasks" \
  "$here/batch_array.sbatch" "$sweep" "$out")
array=${array%%;*}
merge=$(sbatch --parsable "${options[@]}" --dependency=afterany:"$array" \
  "$here/batch_merge.sbatch" "$out")
merge=${merge%%;*}
echo "array job $array: tasks $tasks of $shards shards into $out/shard_*"
echo "merge job $merge: into $out/merged when they end"
