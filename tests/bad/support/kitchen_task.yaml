# A kitchen task that compiles.
kind: task
name: good_kitchen
env: ../../../specs/envs/kitchen.yaml
format: ../../../specs/formats/kitchen.yaml
feedback: [success]
scene:
  draw:
    sodas: "sample(in_category('soda'), 1, 2)"
  start:
    - "all o in sodas: at(o, 'table')"
instruction: "pick up a soda"
goal: "held != none and is(held, 'soda')"
max_steps: 10
