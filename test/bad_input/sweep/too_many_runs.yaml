# 10^4 x 10^4 runs: far beyond what a batch can hold.
name: too_many_runs
base: ../../../experiments/paper/case_b_pendulum.yaml
axes:
  - key: mismatch.added_mass_kg
    range: {start: 0.0, stop: 0.9999, step: 0.0001}
  - key: mismatch.inertia_scale
    range: {start: 1.0, stop: 1.9999, step: 0.0001}
