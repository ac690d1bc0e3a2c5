kind: env
extends: ../../specs/envs/kitchen.yaml
name: bad_rate
policy:
  failure_rate: {pickup: 0.1}
