name: bad
base: ../../../experiments/paper/case_a_circle.yaml
set:
  ? {duration_s: 1}
  : 2
axes:
  - {key: seed, values: [1, 2]}
