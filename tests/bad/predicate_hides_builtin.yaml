kind: env
extends: ../../specs/envs/tabletop_sim.yaml
name: bad_predicate
predicates:
  stacked:
    params: {x: object}
    def: "held == x"
