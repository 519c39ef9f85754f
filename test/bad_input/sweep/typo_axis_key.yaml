# An axis over a scenario key that does not exist (typo of natural_frequency_radps).
name: typo_axis_key
base: ../../../experiments/paper/case_b_pendulum.yaml
axes:
  - key: estimator.natural_frequncy_radps
    values: [1, 3]
