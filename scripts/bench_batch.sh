#!/bin/bash
# Batch throughput figures (issue 6 targets), printed as a table:
#   - runs/hour with --jobs 1 and --jobs 2 and their ratio (target >= 1.8 on 2 free cores);
#   - per-run overhead: the batch wall time that one more run adds at --jobs 1 (batches of 8
#     and 24 runs: the difference over 16) minus what its own simulation loop adds (summary.json
#     wall_time_s), relative to that loop (target <= 5 % of a case-B run); it covers handing the
#     run to a worker, scenario and URDF load, world build, metrics, output and the parent's
#     bookkeeping. The batch's one-time start (the program's, the warm-up run, the first worker)
#     is printed apart. And the same in CPU time, which other load disturbs less: what one more
#     run of 10 ms adds (batches of 5 and 25) against a full run, the batch's start apart;
#   - the parent's peak RSS for a batch of 10 and of 100 short runs (flat in the run count);
#   - whether results.csv is identical for --jobs 1, --jobs 2 and 2 shards merged.
#
#   scripts/bench_batch.sh [BUILD_DIR] [EXTRA --set ...]    (default build/release)
# e.g. scripts/bench_batch.sh build/release runtime.controller_thread=false
# The machine should be otherwise idle: the ratio measures free cores.
#
# 2026-12-24 12:09, build/release, load 0.8-1.1, three runs one after the other: --jobs 1
# 28 900-29 200 runs/h, --jobs 2 54 100-54 500 runs/h (1.83-1.87x); one more run adds 4.9-5.6 ms
# to its 110-114 ms loop (4.5-4.9 %); in CPU a run's fixed cost is 4.7-5.0 ms of a 118-120 ms
# case-B run (3.9-4.1 %), the batch's one-time start 30-34 ms. (Until then the CPU figure was a
# 10 ms run's whole cost in a batch of 5, a fifth of the batch's start included: 11-12 ms, 8.9 %.)
# Where a run's fixed cost goes, from callgrind on `aerowrench run` of a 10 ms case-B run (54 M
# instructions; a full run is 1281 M): the program's start 18 M (dynamic relocation: once per
# batch, the workers are forks of it), load_scenario 18 M (the URDF parsed for the nominal
# vehicle 7 M, the inputs' sha256 6 M), ScenarioRun 9 M (the URDF parsed again and the world
# built by the Plant 7 M), finish 6 M; the rest of the 4.7 ms is the kernel's (pipes, files).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build/release}
shift || true
exe=$(cd "$root" && realpath "$build/aerowrench")
work=$(mktemp -d /tmp/aerowrench_bench_batch.XXXXXX)
trap 'rm -rf "$work"' EXIT
extra=()
for o in "$@"; do extra+=(--set "$o"); done

# 8 full case-B runs (~40 s simulated each): 2 bandwidths x compensation x 2 seeds.
cat > "$work/caseb.yaml" <<YAML
name: bench_case_b
base: $root/experiments/paper/case_b_pendulum.yaml
write_logs: false
axes:
  - {key: estimator.natural_frequency_radps, values: [3, 7]}
compensation: [true, false]
repetitions: {seeds: [1, 2]}
YAML
sed 's/seeds: \[1, 2\]/seeds: [1, 2, 3, 4, 5, 6]/' "$work/caseb.yaml" > "$work/caseb24.yaml"
# Short runs for the memory figure: 1 s of case B, N seeds.
short() {
  cat > "$work/short_$1.yaml" <<YAML
name: bench_short_$1
base: $root/experiments/paper/case_b_pendulum.yaml
write_logs: false
set: {duration_s: 1}
repetitions: {count: $1, first_seed: 1}
YAML
}

now() { date +%s.%N; }
timed_batch() {  # sweep out jobs [more args] -> prints the wall time
  local t0 t1
  t0=$(now)
  "$exe" batch "$1" --out "$2" --jobs "$3" "${@:4}" "${extra[@]}" > /dev/null
  t1=$(now)
  echo "$t1 - $t0" | bc -l
}
# Peak VmRSS of the batch parent only (sampled every 20 ms) [kB].
parent_peak_rss() {
  "$exe" batch "$1" --out "$2" --jobs 2 "${extra[@]}" > /dev/null &
  local pid=$! peak=0 rss
  while kill -0 "$pid" 2> /dev/null; do
    rss=$(awk '/^VmRSS/ {print $2}' "/proc/$pid/status" 2> /dev/null || echo 0)
    [ -n "$rss" ] && [ "$rss" -gt "$peak" ] && peak=$rss
    sleep 0.02
  done
  wait "$pid"
  echo "$peak"
}

t1=$(timed_batch "$work/caseb.yaml" "$work/j1" 1)
t24=$(timed_batch "$work/caseb24.yaml" "$work/j24" 1)
t2=$(timed_batch "$work/caseb.yaml" "$work/j2" 2)
"$exe" batch "$work/caseb.yaml" --out "$work/s1" --jobs 1 --shard 1/2 "${extra[@]}" > /dev/null
"$exe" batch "$work/caseb.yaml" --out "$work/s2" --jobs 1 --shard 2/2 "${extra[@]}" > /dev/null
"$exe" merge "$work/s1" "$work/s2" --out "$work/merged" > /dev/null
loops() {  # the summed simulation loops of a batch [s]
  /usr/bin/python3 - "$1/runs" <<'PY'
import json, os, sys
d = sys.argv[1]
print(sum(json.load(open(os.path.join(d, r, "summary.json")))["wall_time_s"] for r in os.listdir(d)))
PY
}
loop8=$(loops "$work/j1")
loop24=$(loops "$work/j24")
# CPU time (user + sys of the batch and its children, which other load disturbs less), medians
# of 5 batches each at --jobs 1: 5 full case-B runs, and 5 and 25 runs of 10 ms. A run's fixed
# cost is what one more 10 ms run adds (the 25 against the 5, over 20: scenario and URDF load,
# world build, output, the parent's bookkeeping); the batch's one-time start (the program's, the
# plan, the first worker's fork) is the 5 short runs less five of those; a full run is the 5 full
# runs less that start, over 5.
cpu=$(/usr/bin/python3 - "$exe" "$root/experiments/paper/case_b_pendulum.yaml" "$work" \
  "$@" <<'PY'
import os, resource, shutil, statistics, subprocess, sys
exe, base, work, extra = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
def cpu(name, sets, n):
    sweep = os.path.join(work, name + ".yaml")
    with open(sweep, "w") as f:
        f.write(f"name: {name}\nbase: {base}\nwrite_logs: false\nset: {{{sets}}}\n"
                f"repetitions: {{count: {n}, first_seed: 1}}\n")
    out = os.path.join(work, name)
    args = [exe, "batch", sweep, "--out", out, "--jobs", "1"]
    for o in extra:
        args += ["--set", o]
    samples = []
    for _ in range(5):
        shutil.rmtree(out, ignore_errors=True)
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        subprocess.run(args, check=True, stdout=subprocess.DEVNULL)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        samples.append(after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime)
    return statistics.median(samples)
full5 = cpu("cpu_full", "", 5)
short5 = cpu("cpu_short5", "duration_s: 0.01", 5)
short25 = cpu("cpu_short25", "duration_s: 0.01", 25)
fixed = (short25 - short5) / 20
start = short5 - 5 * fixed
print((full5 - start) / 5, fixed, start)
PY
)
short 10
short 100
rss10=$(parent_peak_rss "$work/short_10.yaml" "$work/m10")
rss100=$(parent_peak_rss "$work/short_100.yaml" "$work/m100")
# Peak RSS of the largest process of a batch (the parent or a worker, which runs up to 100 runs)
# [kB], with --jobs 1: flat if a run leaves nothing behind in its worker.
largest_peak_rss() {
  /usr/bin/python3 - "$exe" "$1" "$2" <<'PY'
import resource, subprocess, sys
subprocess.run([sys.argv[1], "batch", sys.argv[2], "--out", sys.argv[3], "--jobs", "1"],
               check=True, stdout=subprocess.DEVNULL)
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)
PY
}
wrss10=$(largest_peak_rss "$work/short_10.yaml" "$work/w10")
wrss100=$(largest_peak_rss "$work/short_100.yaml" "$work/w100")
same=no
if cmp -s "$work/j1/results.csv" "$work/j2/results.csv" &&
  cmp -s "$work/j1/results.csv" "$work/merged/results.csv"; then same=yes; fi

/usr/bin/python3 - "$t1" "$t2" "$t24" "$loop8" "$loop24" "$rss10" "$rss100" "$same" "$*" $cpu "$wrss10" "$wrss100" <<'PY'
import sys
t1, t2, t24, loop8, loop24 = (float(x) for x in sys.argv[1:6])
rss10, rss100, same, extra = int(sys.argv[6]), int(sys.argv[7]), sys.argv[8], sys.argv[9]
cpu_full, cpu_fixed, cpu_start = (float(x) for x in sys.argv[10:13])
wrss10, wrss100 = int(sys.argv[13]), int(sys.argv[14])
runs = 8
per_run = (t24 - t1) / 16
loop = (loop24 - loop8) / 16
start = t1 - loop8 - runs * (per_run - loop)
print(f"case B, 8 runs{' with ' + extra if extra else ''}")
print(f"  --jobs 1: {t1:7.2f} s  {runs / t1 * 3600:8.0f} runs/hour")
print(f"  --jobs 2: {t2:7.2f} s  {runs / t2 * 3600:8.0f} runs/hour   speedup {t1 / t2:.2f}x (target >= 1.8)")
print(f"  one more run at --jobs 1: {per_run * 1000:.1f} ms, of which its simulation loop {loop * 1000:.1f} ms:"
      f" overhead {(per_run - loop) * 1000:.1f} ms = {(per_run - loop) / loop * 100:.1f} % (target <= 5 %)")
print(f"  the batch's one-time start: {start * 1000:.0f} ms")
print(f"  CPU (batch + children): a full case-B run {cpu_full * 1000:.1f} ms; a run's fixed cost"
      f" {cpu_fixed * 1000:.1f} ms = {cpu_fixed / cpu_full * 100:.1f} % of it (target <= 5 %);"
      f" the batch's one-time start {cpu_start * 1000:.0f} ms")
print(f"  parent peak RSS: {rss10 / 1024:.1f} MiB for 10 runs, {rss100 / 1024:.1f} MiB for 100 runs")
print(f"  largest process (a worker): {wrss10 / 1024:.1f} MiB for 10 runs, {wrss100 / 1024:.1f} MiB for 100 runs")
print(f"  results.csv identical for --jobs 1, --jobs 2, 2 shards merged: {same}")
PY
