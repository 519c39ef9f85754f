#!/usr/bin/env bash
# The cluster scripts (experiments/slurm/) on a live Slurm: run under scripts/with_slurm.sh,
#
#   scripts/with_slurm.sh test/slurm/sweep_on_slurm.sh AEROWRENCH_BINARY WORK_DIR
#
# (ctest -L slurm). WORK_DIR is emptied first and kept. Checks, each with the numbers it saw:
#   1. submit.sh runs monte_carlo_noise.yaml (40 runs) as 4 array tasks of 1 CPU and 500M per
#      CPU, and the merge starts after the last task ended;
#   2. task 2, cancelled once it has a row (scancel), ends CANCELLED with a row per run, those it
#      did not finish "timeout" (the batch's SIGTERM handling), and the merge names its shard;
#   3. shard 2 submitted again as README.md says (submit.sh ... 4 2) runs the stopped runs only:
#      the finished ones keep their summary.json, no run has two rows, and the merged results.csv
#      is byte for byte the one of a local `aerowrench batch --jobs 2` of the sweep;
#   4. the CPU count of the task decides the controller thread: "sim thread (hybrid with 1 CPU)"
#      in the 1-CPU tasks, "sim thread (hybrid without compute delay)" with 2 CPUs and JOBS=1
#      (2 CPUs, but no compute delay: lockstep_worker.hpp);
#   5. a task whose time limit (1 min) ends inside a run ends TIMEOUT with every run's row: ok,
#      ok, then timeout (killed), then timeout (not started).
set -euo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: scripts/with_slurm.sh $0 AEROWRENCH_BINARY WORK_DIR" >&2
  exit 2
fi
: "${SLURM_CONF:?no cluster: run this under scripts/with_slurm.sh}"
export AEROWRENCH=$1
work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
submit=$root/experiments/slurm/submit.sh
sweep=$root/experiments/sweeps/monte_carlo_noise.yaml
rm -rf "$work"
mkdir -p "$work"
cd "$work"  # the jobs' output files
started=$(date +%s)

fail() {
  echo "FAIL: $*" >&2
  for out in "$work"/*.out; do
    [[ -f $out ]] && { echo "--- $out" >&2; tail -n 15 "$out" >&2; }
  done
  exit 1
}
note() { echo "[$(($(date +%s) - started)) s] $*"; }

# FIELD of job JOB (an array task: ID_TASK), as `scontrol show job` gives it.
field() {
  scontrol show job -o "$1" | grep -o " $2=[^ ]*" | head -n 1 | cut -d= -f2-
}
# Waits until every task of JOB has ended, at most SECONDS.
wait_ended() {
  local deadline=$(($(date +%s) + $2))
  while scontrol show job -o "$1" | grep -qE "JobState=(PENDING|RUNNING|CONFIGURING|COMPLETING|SUSPENDED|REQUEUED)"; do
    (($(date +%s) < deadline)) || fail "job $1 still running after $2 s: $(squeue)"
    sleep 0.5
  done
}
# The job ids that submit.sh printed: "array job ID: ..." and "merge job ID: ...".
job_id() { awk -v kind="$1" '$1 == kind && $2 == "job" { sub(":", "", $3); print $3 }'; }
rows() { tail -n +2 "$1" | wc -l; }
column_of() { head -n 1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }
epoch() { date -d "$1" +%s; }

# 5 first: its minute runs alongside the rest (1 of the node's CPUs).
limit_out=$(AEROWRENCH_TEST_FAULTS=1 "$submit" --time=1 --cpus-per-task=1 \
  "$root/test/slurm/hang_at_time_limit.yaml" "$work/limit" 1)
limit_array=$(job_id array <<<"$limit_out")
limit_merge=$(job_id merge <<<"$limit_out")
note "time-limit job $limit_array, its merge $limit_merge"

# 1. The sweep as 4 tasks; the local reference meanwhile.
out=$("$submit" --cpus-per-task=1 "$sweep" "$work/mc" 4)
array=$(job_id array <<<"$out")
merge=$(job_id merge <<<"$out")
[[ -n $array && -n $merge ]] || fail "submit.sh printed no job ids: $out"
note "array job $array (4 tasks), merge $merge"
"$AEROWRENCH" batch "$sweep" --out "$work/local" --jobs 2 >"$work/local.log" 2>&1 &
local_batch=$!

# 2. Cancel task 2 once it has a row.
results=$work/mc/shard_2/results.csv
for _ in $(seq 2400); do
  [[ -f $results ]] && (($(rows "$results") >= 1)) && break
  sleep 0.05
done
if ! [[ -f $results ]] || (($(rows "$results") < 1)); then fail "task 2 wrote no row in 120 s"; fi
before=$(rows "$results")
scancel "${array}_2"
note "cancelled task ${array}_2 after $before rows"
wait_ended "$array" 180
wait_ended "$merge" 60
state=$(field "${array}_2" JobState)
[[ $state == CANCELLED ]] || fail "task 2 is $state, not CANCELLED (it ended before the cancel?)"
for task in 1 3 4; do
  [[ $(field "${array}_$task" JobState) == COMPLETED ]] ||
    fail "task $task is $(field "${array}_$task" JobState)"
done
[[ $(rows "$results") -eq 10 ]] || fail "shard 2 has $(rows "$results") rows, not 10"
status=$(column_of "$results" status)
stopped=$(tail -n +2 "$results" | cut -d, -f"$status" | grep -c '^timeout$' || true)
finished=$(tail -n +2 "$results" | cut -d, -f"$status" | grep -c '^ok$' || true)
((stopped >= 1 && finished + stopped == 10)) || fail "shard 2: $finished ok, $stopped timeout"
grep -q 'the batch got SIGTERM' "$results" || fail "shard 2's timeouts do not name the SIGTERM"
note "task 2 CANCELLED: $finished ok, $stopped timeout rows"

for task in 1 2 3 4; do
  cpus=$(field "${array}_$task" NumCPUs)
  memory=$(field "${array}_$task" MinMemoryCPU)
  [[ $cpus == 1 && $memory == 500M ]] || fail "task $task has NumCPUs=$cpus MinMemoryCPU=$memory"
  ended=$(epoch "$(field "${array}_$task" EndTime)")
  (($(epoch "$(field "$merge" StartTime)") >= ended)) || fail "the merge started before task $task ended"
done
[[ $(field "$merge" JobState) == COMPLETED ]] || fail "merge is $(field "$merge" JobState)"
grep -q "shard_2 (shard 2/4): 10 of 10 runs have a row, $stopped of them a failed process" \
  "$work"/aerowrench-merge-"$merge".out || fail "the merge's output does not name shard 2"
note "tasks: 1 CPU, 500M per CPU each; merge started after the last task ended"

# 3. Shard 2 again (README.md "Failures"), on 2 CPUs with one job: its runs get a second thread.
declare -A kept
for dir in "$work"/mc/shard_2/runs/*/; do
  [[ -f $dir/summary.json ]] && kept[$dir]=$(sha256sum <"$dir/summary.json")
done
((${#kept[@]} == finished)) || fail "${#kept[@]} summaries in shard 2 for $finished ok rows"
again=$(JOBS=1 "$submit" --cpus-per-task=2 "$sweep" "$work/mc" 4 2)
again_array=$(job_id array <<<"$again")
again_merge=$(job_id merge <<<"$again")
wait_ended "$again_merge" 180
[[ $(field "${again_array}_2" JobState) == COMPLETED ]] || fail "resubmitted task 2 failed"
[[ $(field "$again_merge" JobState) == COMPLETED ]] || fail "the second merge failed"
grep -q "in shard 2/4 ($stopped run now, $finished already recorded, 0 recovered, $stopped retried)" \
  "$work/aerowrench-batch-${again_array}_2.out" || fail "the resubmitted task did not resume"
for dir in "${!kept[@]}"; do
  [[ $(sha256sum <"$dir/summary.json") == "${kept[$dir]}" ]] || fail "$dir ran again"
done
wait "$local_batch" || fail "the local batch failed: $(cat "$work/local.log")"
merged=$work/mc/merged/results.csv
[[ $(rows "$merged") -eq 40 ]] || fail "merged results have $(rows "$merged") rows, not 40"
[[ $(tail -n +2 "$merged" | cut -d, -f2 | sort -u | wc -l) -eq 40 ]] || fail "a run has two rows"
cmp "$work/local/results.csv" "$merged" || fail "merged results differ from the local batch's"
note "shard 2 resumed: $stopped run again, $finished kept; merged = local batch (40 rows)"

# 4. The controller thread decision in the tasks.
handoff() { grep -ho '"controller_handoff": "[^"]*"' "$@" | cut -d'"' -f4 | sort | uniq -c; }
one_cpu=$(handoff "$work"/mc/shard_{1,3,4}/runs/*/summary.json)
[[ $(echo "$one_cpu" | wc -l) -eq 1 && $one_cpu == *"30 sim thread (hybrid with 1 CPU)" ]] ||
  fail "handoffs on 1 CPU: $one_cpu"
rerun=()
for dir in "$work"/mc/shard_2/runs/*/; do [[ -v kept[$dir] ]] || rerun+=("$dir/summary.json"); done
two_cpus=$(handoff "${rerun[@]}")
[[ $(echo "$two_cpus" | wc -l) -eq 1 &&
  $two_cpus == *"$stopped sim thread (hybrid without compute delay)" ]] ||
  fail "handoffs on 2 CPUs: $two_cpus"
note "controller: ${one_cpu//$'\n'/ } / ${two_cpus//$'\n'/ }"

# 5. The time limit.
wait_ended "$limit_merge" 150
limit_results=$work/limit/shard_1/results.csv
[[ $(field "${limit_array}_1" JobState) == TIMEOUT ]] ||
  fail "the time-limit task is $(field "${limit_array}_1" JobState), not TIMEOUT"
status=$(column_of "$limit_results" status)
statuses=$(tail -n +2 "$limit_results" | cut -d, -f"$status" | tr '\n' ' ')
[[ $statuses == "ok ok timeout timeout " ]] || fail "time-limit shard statuses: $statuses"
grep -q ',timeout,killed: the batch got SIGTERM' "$limit_results" || fail "no killed run"
grep -q ',timeout,not started: the batch got SIGTERM' "$limit_results" || fail "no unstarted run"
[[ $(rows "$work/limit/merged/results.csv") -eq 4 ]] || fail "the time-limit merge lost rows"
elapsed=$(($(epoch "$(field "${limit_array}_1" EndTime)") - $(epoch "$(field "${limit_array}_1" StartTime)")))
note "time limit: TIMEOUT after $elapsed s, rows: $statuses"
note "passed"
