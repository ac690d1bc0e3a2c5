kind: env
extends: ../../specs/envs/tabletop_sim.yaml
name: bad_tabletop
facts:
  wet: {object: object}
