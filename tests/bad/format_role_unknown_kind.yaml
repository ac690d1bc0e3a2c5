# A role naming a kind the format does not have.
extends: ./support/sim_format.yaml
name: role_typo
roles:
  subgoals: gaol
