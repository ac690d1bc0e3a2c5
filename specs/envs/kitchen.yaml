# The paper's kitchen mobile-manipulation setting (appendix A.3/B.3),
# simulated symbolically: 5 locations, household objects with categories,
# drawers, learned-skill failures and a noisy success detector.
kind: env
name: kitchen
description: Office kitchen, symbolic; SayCan skills with failures and disturbances.
backend: kitchen
vocabulary:
  locations:
    far counter: {tags: [counter, surface]}
    near counter: {tags: [counter, surface], drawers: [top drawer, middle drawer, bottom drawer]}
    table: {tags: [surface]}
    trash can: {tags: [disposal]}
    user: {tags: [person]}
  objects:
    coke: {categories: [drink, soda, caffeinated]}
    pepsi: {categories: [drink, soda, caffeinated]}
    sprite: {categories: [drink, soda]}
    7up: {categories: [drink, soda]}
    grapefruit soda: {categories: [drink, soda]}
    lime soda: {categories: [drink, soda]}
    redbull: {categories: [drink, caffeinated]}
    tea: {categories: [drink, caffeinated]}
    water: {categories: [drink]}
    jalapeno chips: {categories: [snack, chips]}
    kettle chips: {categories: [snack, chips]}
    rice chips: {categories: [snack, chips]}
    energy bar: {categories: [snack]}
    apple: {categories: [fruit]}
    sponge: {categories: [cleaning]}
skills:
  find: {object: object}
  pick_up: {object: object}
  go_to: {location: location}
  put_down: {object: object}
  bring: {}
  open: {drawer: drawer}
  close: {drawer: drawer}
  done: {}
policy:
  failure_rate: {pick_up: 0.15, find: 0.05, put_down: 0.05}
  # Adversarial disturbances of the paper's table 3 (used by the suites'
  # "disturbed" variants): the object is knocked out of the gripper, or moved
  # away while the robot looks for it.
  disturbances:
    - {event: drop_held, rate: 0.3, after: [pick_up]}
    - {event: move_object, rate: 0.2, after: [find]}
perception:
  # A learned success detector: it sometimes reports a failed step as done and
  # a done step as failed.
  success: {false_positive: 0.1, false_negative: 0.1}
  # Scene descriptions are human-provided in the paper, so exact; set
  # `mode: noisy` with precision/recall (e.g. ViLD's 0.857/0.72) for a detector.
  objects: {mode: ground_truth}
