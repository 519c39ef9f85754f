# NaN as a swept value.
name: nan_value
base: ../../../experiments/paper/case_b_pendulum.yaml
axes:
  - key: estimator.natural_frequency_radps
    values: [3, .nan]
