kind: env
extends: ../../specs/envs/tabletop_sim.yaml
name: bad_predicate
predicates:
  clear:
    params: {x: object}
    def: "not any o in objects: on(o, y)"
