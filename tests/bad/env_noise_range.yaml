kind: env
extends: ../../specs/envs/tabletop_sim.yaml
name: env_noise_range
policy:
  pick_noise: {sigma: -0.01}
