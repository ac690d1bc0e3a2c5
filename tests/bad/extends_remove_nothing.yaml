# `!remove` on a key the base file does not have.
extends: ./support/sim_format.yaml
name: remove_typo
kinds:
  goals: !remove
