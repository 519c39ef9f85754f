# A range that never reaches its stop.
name: range_zero_step
base: ../../../experiments/paper/case_b_pendulum.yaml
axes:
  - key: mismatch.added_mass_kg
    range: {start: 0.0, stop: 0.4, step: 0}
