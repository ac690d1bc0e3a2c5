# Classic blocksworld, declared entirely in this file (backend: symbolic):
# colored blocks on a table, one gripper. A block can be picked up when
# nothing is on it and the gripper is empty; a held block can be put on the
# table or on a clear block. Picking fails now and then, and sometimes the
# block slips from the gripper on the way.
kind: env
name: blocksworld
description: Blocks on a table and one gripper, declared symbolically.
backend: symbolic
vocabulary:
  kinds:
    block: {colored: true}
  colors:
    red: [200, 40, 40]
    blue: [40, 80, 200]
    green: [40, 160, 60]
    yellow: [230, 200, 40]
    purple: [140, 60, 170]
    orange: [240, 140, 30]
  locations:
    table: {tags: [surface]}
predicates:
  clear:
    params: {x: object}
    def: "not any o in objects: on(o, x)"
    doc: nothing rests on x
skills:
  pick_up: {object: object}
  put_on: {object: object, place: place}
  done: {}
actions:
  pick_up:
    pre: "held == none and clear(object)"
    effects: ["hold object"]
    fails: the block is not free to take
  put_on:
    pre: "held == object and place != object and (place == 'table' or clear(place))"
    effects: ["put object on place"]
    fails: the block is not in the gripper, or the place is not free
policy:
  failure_rate: {pick_up: 0.1}
  disturbances:
    - {event: drop_held, rate: 0.1, after: [pick_up]}
perception:
  success: {false_positive: 0.0, false_negative: 0.0}
  # The gripper reports what it holds.
  channels:
    holding: {object: "held"}
