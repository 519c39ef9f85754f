name: bad
base: ../../../experiments/paper/case_a_circle.yaml
axes:
  - {key: seed, values: [1, 2], values: [3, 4]}
