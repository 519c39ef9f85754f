# A sweep without `base:`.
name: no_base
axes:
  - key: estimator.natural_frequency_radps
    values: [1, 3]
