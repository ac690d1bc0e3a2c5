# A derived function may not call itself, even through a predicate:
# `reach` counts the pallets `deep` selects, and `deep` asks `reach`.
kind: env
extends: ../fixtures/aisles/aisles.yaml
name: function_recursive
functions:
  reach:
    params: {s: location}
    returns: int
    def: "count([p in pallets if deep(p, s)])"
predicates:
  deep:
    params: {p: object, s: location}
    def: "stored(p, s) and reach(s) < 2"
