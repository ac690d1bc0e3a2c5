# `aisle_of(shelf)` is none for a place in no aisle, and an effect needs a
# name: `robot at aisle_of(shelf)` must say what happens when there is none.
kind: env
extends: ../fixtures/aisles/aisles.yaml
name: function_operand_unguarded
actions:
  drive_to:
    effects: ["robot at aisle_of(shelf)"]
