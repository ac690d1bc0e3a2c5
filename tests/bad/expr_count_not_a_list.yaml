# `count` counts the items of a list; a capacity written on `held` (one
# object) would fail when the skill is tried.
kind: env
extends: ../fixtures/warehouse/warehouse.yaml
name: count_not_a_list
actions:
  lower:
    pre: "held == pallet and count(held) < 2"
