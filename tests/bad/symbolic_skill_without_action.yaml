kind: env
extends: ../../specs/envs/blocksworld.yaml
name: bad_blocksworld
skills:
  wipe: {object: object}
