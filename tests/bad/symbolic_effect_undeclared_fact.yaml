kind: env
extends: ../../specs/envs/household.yaml
name: bad_household
actions:
  unlock:
    pre: "locked(door) and held != none and fits(held, door)"
    effects: ["del lockd(door)"]
