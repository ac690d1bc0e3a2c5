# A function's definition must give what `returns:` says: a count is an
# integer, not a location.
kind: env
extends: ../fixtures/aisles/aisles.yaml
name: function_returns_mismatch
functions:
  fullest:
    params: {a: location}
    returns: location
    def: "count([s in tagged('shelf') if aisle_of(s) == a and free(s) == 0])"
