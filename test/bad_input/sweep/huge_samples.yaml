# An absurd sample count.
name: huge_samples
base: ../../../experiments/paper/case_b_pendulum.yaml
axes:
  - key: mismatch.thrust_coeff_scale
    distribution: {normal: [1.0, 0.05]}
    samples: 1e12
