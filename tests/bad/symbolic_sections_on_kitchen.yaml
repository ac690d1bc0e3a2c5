kind: env
extends: ../../specs/envs/kitchen.yaml
name: bad_kitchen
facts:
  wet: {object: object}
