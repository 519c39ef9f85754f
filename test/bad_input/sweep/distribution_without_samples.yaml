# A distribution axis needs `samples:`.
name: distribution_without_samples
base: ../../../experiments/paper/case_b_pendulum.yaml
axes:
  - key: mismatch.thrust_coeff_scale
    distribution: {uniform: [0.9, 1.1]}
