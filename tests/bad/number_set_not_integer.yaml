# A number's value is an integer: the held pallet is not one.
kind: env
extends: ../fixtures/counter/depot.yaml
name: set_not_integer
actions:
  recharge:
    effects: ["set charge to held"]
