#!/usr/bin/env bash
# Builds the libFuzzer targets (preset fuzz: clang, ASan + UBSan) and runs each for a bounded
# time, seeded from the shipped files and the bad-input corpus. CI runs it with 60 s per target
# (.ci/run); longer runs: scripts/fuzz.sh 600.
#   scripts/fuzz.sh [SECONDS_PER_TARGET]   (default 60)
# A finding (a crash, an ASan or UBSan report, an input slower than 25 s, more than 2 GB of
# memory) is saved in build/fuzz/findings/<target>/, printed in base64 so that the log keeps it,
# and makes the script exit 1 after every target has run. Fix it, then add the input to
# test/bad_input/ with its expected message: the normal test suite replays it from then on.
# -report_slow_units=25 keeps the slow limit at 25 s: by default libFuzzer also saves every
# input slower than 10 s (slow-unit-*), which this script would count as a finding.
# Debian's libraries (TinyXML, urdfdom, yaml-cpp, assimp) are not instrumented: ASan sees their
# bad reads only where they call memcpy and the like, so a finding there may not recur when its
# input is run alone. valgrind sees them: `valgrind build/release/aerowrench inspect INPUT`.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
if ! [[ $seconds =~ ^[1-9][0-9]*$ ]]; then
  echo "scripts/fuzz.sh: SECONDS_PER_TARGET is '$seconds': expected a positive whole number" >&2
  exit 2
fi
scripts/install-deps.sh
cmake --preset fuzz
cmake --build --preset fuzz --target aerowrench_urdf_fuzzer aerowrench_scenario_fuzzer \
  aerowrench_sweep_fuzzer
found=0
for target in urdf scenario sweep; do
  binary=build/fuzz/fuzz/aerowrench_${target}_fuzzer
  corpus=build/fuzz/corpus/$target findings=build/fuzz/findings/$target
  mkdir -p "$corpus" "$findings"
  case $target in
    urdf) seeds=(urdf test/bad_input/urdf test/sim/data) ;;
    scenario) seeds=(experiments/paper experiments/manipulation experiments/faults
                     test/bad_input/scenario) ;;
    sweep) seeds=(experiments/sweeps test/bad_input/sweep) ;;
  esac
  existing=()
  for s in "${seeds[@]}"; do [[ -d $s ]] && existing+=("$s"); done
  echo "fuzz: $target for ${seconds}s (seeds: ${existing[*]})"
  status=0
  "$binary" "$corpus" "${existing[@]}" -max_total_time="$seconds" -timeout=25 \
    -report_slow_units=25 -rss_limit_mb=2048 -artifact_prefix="$findings/" -print_final_stats=1 \
    >"$findings.log" 2>&1 || status=$?
  grep -E "stat::number_of_executed_units|stat::peak_rss|ERROR|SUMMARY|Done" "$findings.log" || true
  mapfile -t inputs < <(find "$findings" -type f)
  if [[ $status -ne 0 || ${#inputs[@]} -gt 0 ]]; then
    found=1
    echo "fuzz: $target FOUND a problem (exit $status); log: $findings.log" >&2
    tail -n 40 "$findings.log" >&2
    for input in "${inputs[@]}"; do
      echo "fuzz: $target input $input (base64):" >&2
      base64 "$input" >&2
    done
  else
    echo "fuzz: $target: no findings"
  fi
done
exit $found
