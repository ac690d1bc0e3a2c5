kind: env
extends: ../../specs/envs/tabletop_sim.yaml
name: bad_predicate
predicates:
  shade:
    params: {x: object}
    def: "color(x)"
