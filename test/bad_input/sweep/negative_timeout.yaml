# A negative per-run timeout.
name: negative_timeout
base: ../../../experiments/paper/case_b_pendulum.yaml
timeout_s: -5
