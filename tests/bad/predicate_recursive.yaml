kind: env
extends: ../../specs/envs/tabletop_sim.yaml
name: bad_predicate
predicates:
  above:
    params: {a: object, b: object}
    def: "on(a, b) or any o in objects: on(a, o) and below(o, b)"
  below:
    params: {a: object, b: object}
    def: "above(b, a)"
