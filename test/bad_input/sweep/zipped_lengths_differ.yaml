# Zipped axes must have the same number of values.
name: zipped_lengths_differ
base: ../../../experiments/paper/case_c_fan.yaml
axes:
  - zipped:
      - {key: 'disturbances[0].exit_speed_mps', values: [2.0, 5.2, 6.0]}
      - {key: metrics.hold_skip_s, values: [6.0, 4.0]}
