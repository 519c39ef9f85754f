# A misspelt key in the overrides every run gets.
name: set_typo
base: ../../../experiments/paper/case_b_pendulum.yaml
set:
  duraton_s: 20
