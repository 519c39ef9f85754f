#!/bin/bash
# What writing the log costs a run (issue 21 target: <= 3 % of the run's CPU): `aerowrench run`
# of each scenario with log.csv, with the binary log.bin (log.format: binary) and with no log,
# alternated REPS rounds, medians of the process's CPU (user + sys) and wall seconds. With a second binary (BEFORE) both binaries run alternated too,
# and their log.csv files are compared byte for byte.
#
#   scripts/bench_log.sh [BUILD_DIR] [REPS] [BEFORE_BINARY]
#     (defaults: build/release, 7, none; scenarios: case_b_pendulum, arm_swing, pick_and_place)
# Ratios are measured side by side in one run; absolute times depend on the machine's load
# (printed with the table).
#
# 2026-12-24, 7 rounds at load 3.0 (other work on the 2 cores), the binary before and after the
# 256 kB stdio buffer of csv_log_writer.cpp (one write() per 100-row flush: 41 write() calls per
# case-B run instead of 869, strace -c), logs identical: the log costs case_b_pendulum 9.9 ->
# 6.4 % of its CPU, arm_swing 7.0 -> 5.2 %, pick_and_place 6.9 -> 4.7 %. What is left is mostly
# std::to_chars (libstdc++ 12's shortest round-trip, ~80-250 ns a value, ~70 values a row, perf):
# the 3 % target is not met yet.
# 2026-12-24, 5 rounds at load 2.0, the binary before and after the closed loop's cuts (bench/
# closed_loop_bench.cpp), logs identical: case_b_pendulum 9.2 -> 12.1 % (the loop got cheaper,
# the log did not), arm_swing 9.0 -> 7.8 %, pick_and_place 7.1 -> 6.7 % (5 rounds: +-2 points).
# In instructions (callgrind, case B, inline): the log adds 173 M to the run's 1281 M (13.5 %),
# 140 M of it in std::to_chars (466 instructions a value, 79 values a row). The formatter options
# measured (callgrind, 10^5 random full-precision doubles, -O2): libstdc++ 12's std::to_chars 570
# instructions a value, fmt 9's fmt::format_to(FMT_COMPILE("{}")) (Dragonbox, libfmt-dev) 505,
# the same bytes for every value: 12 % of the formatting, 1-2 points of the log's cost, so fmt
# is not used. The 3 % needs a binary log with a converter (not done).
# 2026-12-24, the binary log (log.format: binary, runtime/binary_log_writer.hpp), 7 rounds at load
# 1.3-1.5, the pose log off in all three modes: log.csv costs case_b_pendulum 11.4 %, arm_swing
# 7.2 %, pick_and_place 7.8 %; log.bin 3.4 %, 3.1 %, 4.1 % in this CPU measure, which holds the
# kernel's time as noise. Exact: callgrind, case B inline, 1286.5 M instructions with log.bin
# against 1282.4 M without a log (+0.3 %); perf stat -r 11..15 user time with log.bin equal to
# no log within 0.5 % (case B 134.3 / 134.9 ms, arm_swing 234.0 / 231.4, pick 343.5 / 348.7),
# log.csv +12.4 %, +5.4 %, +3.8 %. log.csv stays the default (every figure and tool reads it);
# log.bin meets the 3 % target.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build/release}
reps=${2:-7}
before=${3:-}
exe=$(cd "$root" && realpath "$build/aerowrench")
work=$(mktemp -d /tmp/aerowrench_bench_log.XXXXXX)
trap 'rm -rf "$work"' EXIT
python3 - "$root" "$exe" "$reps" "$work" "$before" <<'PY'
import filecmp, os, statistics, subprocess, sys, time
root, exe, reps, work, before = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], sys.argv[5]
scenarios = ["paper/case_b_pendulum", "manipulation/arm_swing", "manipulation/pick_and_place"]
binaries = {"after": exe, **({"before": before} if before else {})}
def timed(argv):
    start = time.perf_counter()
    proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    if status != 0:
        sys.exit(f"failed ({status}): {' '.join(argv)}")
    return wall, usage.ru_utime + usage.ru_stime
print(f"load before: {open('/proc/loadavg').read().split()[:3]}")
# The pose log off in every mode: with log.csv=false its "auto" writes none (its own cost:
# bench/pose_log_bench.cpp, docs/log-format.md).
NO_POSES = ["--set", "log.poses=off"]
MODES = {"true": ["--set", "log.csv=true"] + NO_POSES, "false": ["--set", "log.csv=false"] + NO_POSES,
         "binary": ["--set", "log.format=binary"] + NO_POSES}
rows = {}
for scenario in scenarios:
    path = f"{root}/experiments/{scenario}.yaml"
    name = os.path.basename(scenario)
    for _ in range(reps):
        for label, binary in binaries.items():
            for log, settings in MODES.items():
                if log == "binary" and label == "before":
                    continue  # an older binary may not know log.format
                out = f"{work}/{label}_{name}_{log}"
                argv = [binary, "run", path, "--out", out] + settings
                rows.setdefault((name, label, log), []).append(timed(argv))
    if before:
        same = filecmp.cmp(f"{work}/after_{name}_true/log.csv", f"{work}/before_{name}_true/log.csv",
                           shallow=False)
        print(f"{name}: log.csv before and after {'identical' if same else 'DIFFER'}")
print(f"load after:  {open('/proc/loadavg').read().split()[:3]}")
print(f"medians of {reps}; the log's cost = (CPU with log) / (CPU without) - 1")
print(f"{'scenario':<18}{'binary':>8}{'log':>8}{'cpu log on':>12}{'cpu log off':>13}"
      f"{'log cost':>10}{'wall on/off':>13}")
for (name, label, log) in sorted(rows):
    if log == "false":
        continue
    on, off = rows[(name, label, log)], rows[(name, label, "false")]
    con, coff = statistics.median(c for _, c in on), statistics.median(c for _, c in off)
    won, woff = statistics.median(w for w, _ in on), statistics.median(w for w, _ in off)
    kind = "log.bin" if log == "binary" else "log.csv"
    print(f"{name:<18}{label:>8}{kind:>8}{con:>12.3f}{coff:>13.3f}{100 * (con / coff - 1):>9.1f}%"
          f"{won / woff:>13.3f}")
PY
