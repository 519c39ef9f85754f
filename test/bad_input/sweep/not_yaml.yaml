# Not YAML at all: an unterminated flow list.
name: [not_yaml
base: ../../../experiments/paper/case_b_pendulum.yaml
