# Twelve steps: the apple is in the garden behind the locked front door;
# its key is in the closed chest in the living room.
kind: task
name: fetch_the_apple
env: ../../envs/household.yaml
format: ../../formats/household.yaml
feedback: [success, room, scene]
scene:
  draw:
    fixtures: "of_kind('door') + of_kind('container')"
    things: "['apple', 'brass key', 'ball']"
  start:
    - "in('chest', 'living room')"
    - "in('brass key', 'chest')"
    - "at('apple', 'garden')"
    - "at('ball', 'kitchen')"
    - "at('toy box', 'living room')"
    - "at('cupboard', 'kitchen')"
instruction: "bring the apple from the garden to the kitchen"
goal: "at('apple', 'kitchen') and held == none"
max_steps: 30
