# The simulated tabletop of the paper's sim setting (appendix A.1/B.1), on the
# workspace of the Socratic Models / SayCan pick-and-place environment.
kind: env
name: tabletop_sim
description: Simulated tabletop with 4 cm blocks and bowls; ground-truth perception.
backend: tabletop
units: m
workspace:
  x: [-0.3, 0.3]
  y: [-0.8, -0.2]
  margin: 0.1
  min_distance: 0.15
  spawn_z: 0.03
vocabulary:
  colors:
    blue: [78, 121, 167]
    red: [255, 87, 89]
    green: [89, 169, 79]
    orange: [242, 142, 43]
    yellow: [237, 201, 72]
    purple: [176, 122, 161]
    pink: [255, 157, 167]
    cyan: [118, 183, 178]
    brown: [156, 117, 95]
    gray: [186, 176, 172]
  kinds:
    block: {colored: true, shape: box, size: [0.04, 0.04, 0.04], mass: 0.01}
    bowl: {colored: true, shape: bowl, size: [0.12, 0.05], fixed: true}
  locations:
    top left corner: {xy: [-0.25, -0.25], tags: [corner]}
    top side: {xy: [0.0, -0.25], tags: [side]}
    top right corner: {xy: [0.25, -0.25], tags: [corner]}
    left side: {xy: [-0.25, -0.5], tags: [side]}
    middle: {xy: [0.0, -0.5], tags: [middle]}
    right side: {xy: [0.25, -0.5], tags: [side]}
    bottom left corner: {xy: [-0.25, -0.75], tags: [corner]}
    bottom side: {xy: [0.0, -0.75], tags: [side]}
    bottom right corner: {xy: [0.25, -0.75], tags: [corner]}
skills:
  pick_place: {pick: object, place: place}
  done: {}
policy:
  # CLIPort-like placement error; test-time disturbances as in the paper's
  # evaluation ("with test-time disturbances").
  pick_noise: {sigma: 0.01, cap: 1.5}
  disturbances:
    - {event: knock_object, rate: 0.1, after: [pick_place]}
perception:
  # Success: the picked object within 4 cm (x-y) of the place object and
  # higher than it; no height rule when the target is a location.
  success: {xy_threshold: 0.04, require_higher: true}
  objects: {mode: ground_truth}
# Relations goals may use besides the built-in ones (see docs/language.md).
predicates:
  clear:
    params: {x: place}
    def: "not any o in objects: on(o, x)"
    doc: nothing rests on or in x
  sorted_by_color:
    def: "all b in blocks: on(b, bowl(color(b)))"
    doc: every block is in the bowl of its color
