# A predicate that calls itself through the field form `x.name`.
kind: env
extends: ../../specs/envs/tabletop_sim.yaml
name: bad_field_predicate
predicates:
  tidy:
    params: {a: object}
    def: "a.tidy and on(a, a)"
