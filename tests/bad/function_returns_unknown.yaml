# `returns:` names a type a function can give; `bool` is a predicate's.
kind: env
extends: ../fixtures/aisles/aisles.yaml
name: function_returns_unknown
functions:
  full:
    params: {s: location}
    returns: bool
    def: "free(s) == 0"
