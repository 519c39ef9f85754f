# Two runs with the same parameters.
name: duplicate_runs
base: ../../../experiments/paper/case_b_pendulum.yaml
axes:
  - key: estimator.natural_frequency_radps
    values: [3, 3]
