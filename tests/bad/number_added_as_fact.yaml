# A number has a value, not a truth: `add` and `del` are for facts.
kind: env
extends: ../fixtures/counter/depot.yaml
name: added_as_fact
actions:
  recharge:
    effects: ["add charge()"]
