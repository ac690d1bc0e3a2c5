# The paper's kitchen mobile-manipulation setting (appendix A.3/B.3),
# declared on the symbolic backend: 5 locations, household objects with
# categories, three drawers at the near counter, SayCan's skills with their
# preconditions, learned-skill failures, adversarial disturbances and a
# noisy success detector.
kind: env
name: kitchen
description: Office kitchen, symbolic; SayCan skills with failures and disturbances.
backend: symbolic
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
predicates:
  shut_away:
    params: {o: object}
    def: >-
      (in(o, 'top drawer') and not open('top drawer'))
      or (in(o, 'middle drawer') and not open('middle drawer'))
      or (in(o, 'bottom drawer') and not open('bottom drawer'))
    doc: the object is in a closed drawer
  drawer_open_here:
    def: >-
      robot == 'near counter'
      and (open('top drawer') or open('middle drawer') or open('bottom drawer'))
    doc: the robot is at an open drawer
skills:
  find: {object: object}
  pick_up: {object: object}
  go_to: {location: location}
  put_down: {object: object}
  bring: {}
  open: {drawer: drawer}
  close: {drawer: drawer}
  done: {}
actions:
  find:
    pre: "held == object or not shut_away(object)"
    effects: ["when held != object: robot at location_of(object)"]
    fails: "the {object} is in a closed drawer"
  pick_up:
    pre: "held == object or (held == none and location_of(object) == robot and not shut_away(object))"
    effects: ["hold object"]
    fails:
      - {when: "held != none", says: "the gripper already holds the {held}"}
      - {says: "the {object} is not within reach"}
  go_to:
    effects: ["robot at location"]
  put_down:
    # At an open drawer, into it (the first open one, top to bottom).
    pre: "held == object"
    effects:
      - "when drawer_open_here and open('top drawer'): put object in 'top drawer'"
      - "when drawer_open_here and open('middle drawer') and not open('top drawer'): put object in 'middle drawer'"
      - "when drawer_open_here and open('bottom drawer') and not open('top drawer') and not open('middle drawer'): put object in 'bottom drawer'"
      - "when not drawer_open_here: put object at robot"
    fails:
      - {when: "held == none", says: the gripper is empty}
      - {says: "the gripper holds the {held}, not the {object}"}
  bring:
    pre: "held != none"
    effects: ["robot at 'user'"]
    fails: the gripper is empty
  open:
    pre: "held == none and robot == 'near counter'"
    effects: ["open drawer"]
    fails: &not_at_drawer
      - {when: "robot != 'near counter'", says: "the {drawer} is not within reach"}
      - {says: the gripper is full}
  close:
    pre: "held == none and robot == 'near counter'"
    effects: ["close drawer"]
    fails: *not_at_drawer
start:
  - "robot at 'user'"
policy:
  # SayCan's affordance as in the paper: 1 when the action's objects are
  # in the scene (`preconditions` would score what can run now).
  affordance: objects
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
