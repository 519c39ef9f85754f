# The time-limit test of test/slurm/sweep_on_slurm.sh: four runs of case B, the last two of which
# never end (the test-only fault hook, AEROWRENCH_TEST_FAULTS=1; docs/batch.md), and no per-run
# timeout, so only the Slurm task's time limit stops the batch: with one job, runs 0 and 1 are
# ok, run 2 is killed and run 3 never starts.
name: hang_at_time_limit
base: ../../experiments/paper/case_b_pendulum.yaml
write_logs: false
timeout_s: 0
axes:
  - key: debug.test_fault
    values: [none, hang]
repetitions: {seeds: [1, 2]}
