kind: env
extends: ../../specs/envs/kitchen.yaml
name: env_skill_not_implemented
skills:
  wipe: {object: object}
  find: {thing: object}
