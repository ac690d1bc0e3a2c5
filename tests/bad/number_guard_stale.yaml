# The precondition is what holds before the action: once another effect
# has changed the state (the robot moved), `load(robot)` is another
# shelf's load, and `load(robot) < 2` no longer bounds it.
kind: env
extends: ../fixtures/counter/depot.yaml
name: guard_stale
actions:
  drive:
    pre: "place != robot and charge > 0 and load(place) < 2"
    effects: ["set charge to charge - 1", "robot at place", "set load(robot) to load(robot) + 1"]
