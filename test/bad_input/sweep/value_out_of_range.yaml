# A swept value the scenario rejects (a negative added mass).
name: value_out_of_range
base: ../../../experiments/paper/case_b_pendulum.yaml
axes:
  - key: mismatch.inertia_scale
    values: [1.0, -0.5]
