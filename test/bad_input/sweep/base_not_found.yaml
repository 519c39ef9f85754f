# `base:` names a scenario that does not exist.
name: base_not_found
base: ../../../experiments/paper/no_such_case.yaml
