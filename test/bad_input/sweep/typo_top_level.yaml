# A misspelt top-level sweep key.
name: typo_top_level
base: ../../../experiments/paper/case_b_pendulum.yaml
repetition: {seeds: [1, 2]}
