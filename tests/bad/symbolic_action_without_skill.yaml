kind: env
extends: ../../specs/envs/blocksworld.yaml
name: bad_blocksworld
actions:
  pick:
    pre: "held == none"
    effects: ["hold object"]
