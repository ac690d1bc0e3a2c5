# `free(shelf)` is derived as `2 - count(...)`: check sees no lowest value,
# so `set left to free(shelf) - 1` needs a guard such as `free(shelf) > 0`
# (as the fixture's precondition has) to stay within 0..2.
kind: env
extends: ../fixtures/aisles/aisles.yaml
name: function_set_unguarded
actions:
  lower:
    pre: "held == pallet and robot == aisle_of(shelf)"
    effects:
      - "set left to free(shelf) - 1"
      - "put pallet at shelf"
