# The toys lie in two rooms; the toy box is shut.
kind: task
name: box_the_toys
env: ../../envs/household.yaml
format: ../../formats/household.yaml
feedback: [success, room, scene]
scene:
  draw:
    fixtures: "of_kind('door') + of_kind('container')"
    toys: "in_category('toy')"
  start:
    - "at('toy box', 'living room')"
    - "at('chest', 'living room')"
    - "at('cupboard', 'kitchen')"
    - "at(toys[0], choice(['hall', 'kitchen']))"
    - "at(toys[1], choice(['kitchen', 'living room']))"
instruction: "put the toys in the toy box"
goal: "all t in toys: in(t, 'toy box')"
max_steps: 24
