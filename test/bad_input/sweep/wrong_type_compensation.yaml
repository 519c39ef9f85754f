# `compensation` takes a list of booleans.
name: wrong_type_compensation
base: ../../../experiments/paper/case_b_pendulum.yaml
compensation: [true, maybe]
