kind: env
extends: ../../specs/envs/kitchen.yaml
name: bad_rate
policy:
  failure_rate: {pick_up: 1.5}
