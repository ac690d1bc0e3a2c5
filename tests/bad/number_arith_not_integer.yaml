# `+` on a number and a name passes no type check: it would fail at run
# time.
kind: env
extends: ../fixtures/counter/depot.yaml
name: arith_not_integer
actions:
  recharge:
    pre: "robot == 'dock' and charge + robot < 3"
