kind: env
extends: ../../specs/envs/blocksworld.yaml
name: bad_blocksworld
actions:
  pick_up:
    pre: "location_of(object)"
    effects: ["hold object"]
