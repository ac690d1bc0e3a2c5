# `set charge to charge - 1` with nothing keeping `charge` above 0: the
# battery could go to -1, out of its range 0..3, at run time. `check`
# needs a guard (`charge > 0` in the precondition) that bounds it.
kind: env
extends: ../fixtures/counter/depot.yaml
name: set_unguarded
actions:
  drive:
    pre: "place != robot"
