kind: env
extends: ../../specs/envs/household.yaml
name: bad_fails
actions:
  unlock:
    pre: "locked(door)"
    effects: ["del locked(door)"]
    fails: "the {key} does not fit the {door}"
