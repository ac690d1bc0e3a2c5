# A definition that is true or false is a predicate, not a function.
kind: env
extends: ../fixtures/aisles/aisles.yaml
name: function_returns_condition
functions:
  full:
    params: {s: location}
    returns: int
    def: "free(s) == 0"
