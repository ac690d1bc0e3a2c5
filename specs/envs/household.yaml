# A small house, declared entirely in this file (backend: symbolic): rooms
# joined by doors, a locked door and the key that opens it, objects in
# containers that must be opened first. The robot walks between rooms it
# has a passage to, carries one thing at a time, and reports which room it
# is in (the `room` channel) and what it sees there (`scene`).
kind: env
name: household
description: Rooms, doors, a locked door with its key, containers; declared symbolically.
backend: symbolic
vocabulary:
  kinds:
    door: {categories: [fixed]}
    container: {categories: [fixed]}
    key: {}
    item: {}
  objects:
    front door: {kind: door}
    garden door: {kind: door}
    cellar door: {kind: door}
    kitchen door: {kind: door}
    living room door: {kind: door}
    toy box: {kind: container}
    cupboard: {kind: container}
    chest: {kind: container}
    brass key: {kind: key}
    iron key: {kind: key}
    apple: {kind: item, categories: [fruit, food]}
    bread: {kind: item, categories: [food]}
    ball: {kind: item, categories: [toy]}
    teddy bear: {kind: item, categories: [toy]}
    book: {kind: item}
    torch: {kind: item}
  locations:
    hall: {tags: [room, surface]}
    kitchen: {tags: [room, surface]}
    living room: {tags: [room, surface]}
    garden: {tags: [room, surface]}
    cellar: {tags: [room, surface]}
facts:
  # A door joins two rooms (either way).
  connects: {door: object, a: location, b: location}
  locked: {door: object}
  # Which key opens which door.
  fits: {key: object, door: object}
predicates:
  door_between:
    params: {d: object, a: location, b: location}
    def: "connects(d, a, b) or connects(d, b, a)"
  passage:
    params: {a: location, b: location}
    def: "any d in doors: door_between(d, a, b) and not locked(d)"
    doc: an unlocked door joins the two rooms
  within_reach:
    params: {o: object}
    def: "location_of(o) == robot and not any c in containers: in(o, c) and not open(c)"
    doc: the object is in this room and not shut away in a container
skills:
  go_to: {location: location}
  pick_up: {object: object}
  put_down: {object: object}
  put_in: {object: object, container: object}
  open: {object: object}
  close: {object: object}
  unlock: {door: object}
  done: {}
actions:
  go_to:
    pre: "location != robot and passage(robot, location)"
    effects: ["robot at location"]
    fails: there is no open way from here
  pick_up:
    pre: "held == none and within_reach(object) and not is(object, 'fixed')"
    effects: ["hold object"]
    fails: it is not within reach, or the hands are full
  put_down:
    pre: "held == object"
    effects: ["put object at robot"]
  put_in:
    pre: "held == object and kind(container) == 'container' and location_of(container) == robot and open(container)"
    effects: ["put object in container"]
    fails: the container is not open here
  open:
    pre: "held == none and kind(object) == 'container' and location_of(object) == robot and not open(object)"
    effects: ["open object"]
  close:
    pre: "held == none and kind(object) == 'container' and location_of(object) == robot and open(object)"
    effects: ["close object"]
  unlock:
    pre: "locked(door) and held != none and fits(held, door) and any b in locations: door_between(door, robot, b)"
    effects: ["del locked(door)"]
    fails: the robot needs the right key, at the door
start:
  - "robot at 'hall'"
  - "add connects('front door', 'hall', 'garden')"
  - "add connects('garden door', 'kitchen', 'garden')"
  - "add connects('cellar door', 'kitchen', 'cellar')"
  - "add connects('kitchen door', 'hall', 'kitchen')"
  - "add connects('living room door', 'hall', 'living room')"
  - "add fits('brass key', 'front door')"
  - "add fits('iron key', 'cellar door')"
  - "add locked('front door')"
  - "add locked('cellar door')"
  - "add locked('garden door')"
policy:
  failure_rate: {pick_up: 0.05, unlock: 0.1}
  disturbances:
    # A draught slams the garden door shut and it latches.
    - {after: [go_to], rate: 0.05, when: "robot == 'garden'", effects: ["add locked('garden door')"], says: the garden door slammed shut and latched}
perception:
  success: {false_positive: 0.0, false_negative: 0.0}
  channels:
    room: {name: "robot"}
