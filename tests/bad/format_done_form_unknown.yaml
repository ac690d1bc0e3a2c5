# The done role names an action form that does not exist.
extends: ./support/sim_format.yaml
name: done_typo
roles:
  done: Done
