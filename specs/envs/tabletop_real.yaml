# The paper's real tabletop setting (appendix A.2/B.2), simulated: blocks,
# fruits, bottles and plates, a noisy pick-and-place policy and a detector
# that only sees what a top-down camera can see.
kind: env
name: tabletop_real
description: Real-robot tabletop, simulated; detector feedback with occlusion.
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
    plate: {colored: true, shape: plate, size: [0.2, 0.02], fixed: true}
    fruit: {shape: sphere, size: [0.05], mass: 0.05, categories: [fruit]}
    bottle: {shape: cylinder, size: [0.05, 0.12], mass: 0.08, categories: [bottle]}
  objects:
    apple: {kind: fruit, color: red}
    strawberry: {kind: fruit, color: pink}
    plum: {kind: fruit, color: purple}
    ketchup bottle: {kind: bottle, color: red}
    mustard bottle: {kind: bottle, color: yellow}
    soft drink bottle: {kind: bottle, color: brown}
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
  stop: {}
policy:
  # Planar offset ~ N(0, sigma), uniform angle, capped at 1.5 sigma.
  # sigma = 1.5 cm for block stacking (sorting overrides it to 0.7 cm).
  pick_noise: {sigma: 0.015, cap: 1.5}
  # The real policy's grasps sometimes fail (the suction cup misses).
  failure_rate: {pick_place: 0.1}
perception:
  # Detected centre vs intended place under 3 cm (stacking; sorting: 10 cm).
  success: {xy_threshold: 0.03, detected: true}
  objects: {mode: ground_truth, occlusion: true, position_sigma: 0.003}
