# The sub-goal kind removed, its relations kept: nothing carries sub-goals.
extends: ./support/sim_format.yaml
name: no_goal_kind
kinds:
  goal: !remove
