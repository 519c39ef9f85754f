#!/bin/bash
# The controller hand-off timed as whole processes (issue 21): `aerowrench run` of each scenario
# with the controller inline (runtime.controller_thread=false) and in the default mode (thread,
# hybrid hand-off), compute delay 0 and 1, on one CPU (taskset -c 1) and on two. The variants
# of one scenario run alternated, REPS rounds; it prints the median wall and CPU (user + sys)
# seconds of each and its ratio to inline on the same CPUs and delay (target: <= 1.05).
#
#   scripts/bench_handoff.sh [BUILD_DIR] [REPS] [SCENARIO.yaml...]
#     (defaults: build/release, 5, case_b_pendulum, arm_swing, pick_and_place; logs off)
# Ratios are measured side by side in one run; absolute times depend on the machine's load
# (printed with the table).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build/release}
reps=${2:-5}
shift $(($# < 2 ? $# : 2))
scenarios=("$@")
if [ ${#scenarios[@]} -eq 0 ]; then
  scenarios=("$root/experiments/paper/case_b_pendulum.yaml"
    "$root/experiments/manipulation/arm_swing.yaml"
    "$root/experiments/manipulation/pick_and_place.yaml")
fi
exe=$(cd "$root" && realpath "$build/aerowrench")
work=$(mktemp -d /tmp/aerowrench_bench_handoff.XXXXXX)
trap 'rm -rf "$work"' EXIT
python3 - "$exe" "$reps" "$work" "${scenarios[@]}" <<'PY'
import os, statistics, subprocess, sys, time
exe, reps, work, scenarios = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4:]
def timed(argv):
    start = time.perf_counter()
    proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    if status != 0:
        sys.exit(f"failed ({status}): {' '.join(argv)}")
    return wall, usage.ru_utime + usage.ru_stime
print(f"load before: {open('/proc/loadavg').read().split()[:3]}")
rows = {}
for scenario in scenarios:
    name = os.path.basename(scenario)[:-5]
    for _ in range(reps):
        for cpus in (1, 2):
            pin = ["taskset", "-c", "1"] if cpus == 1 else []
            for delay in (0, 1):
                for mode in ("inline", "default"):
                    argv = pin + [exe, "run", scenario, "--out", f"{work}/out", "--set",
                                  "log.csv=false", "--set", f"runtime.delay_periods={delay}"]
                    if mode == "inline":
                        argv += ["--set", "runtime.controller_thread=false"]
                    rows.setdefault((name, cpus, delay, mode), []).append(timed(argv))
print(f"load after:  {open('/proc/loadavg').read().split()[:3]}")
print(f"medians of {reps}, wall and CPU (user + sys) seconds of the whole process")
print(f"{'scenario':<18}{'cpus':>5}{'delay':>6}{'inline wall/cpu':>19}{'default wall/cpu':>19}"
      f"{'wall ratio':>11}{'cpu ratio':>10}")
for (name, cpus, delay, mode) in sorted(rows):
    if mode != "inline":
        continue
    i, d = rows[(name, cpus, delay, "inline")], rows[(name, cpus, delay, "default")]
    iw, ic = statistics.median(w for w, _ in i), statistics.median(c for _, c in i)
    dw, dc = statistics.median(w for w, _ in d), statistics.median(c for _, c in d)
    print(f"{name:<18}{cpus:>5}{delay:>6}{iw:>10.3f}/{ic:<8.3f}{dw:>10.3f}/{dc:<8.3f}"
          f"{dw / iw:>11.3f}{dc / ic:>10.3f}")
PY
