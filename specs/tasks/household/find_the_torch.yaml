# The torch is in one of the closed containers; bring it to the hall.
kind: task
name: find_the_torch
env: ../../envs/household.yaml
format: ../../formats/household.yaml
feedback: [success, room, scene]
scene:
  draw:
    fixtures: "of_kind('door') + of_kind('container')"
    things: "['torch', 'bread']"
    hiding: "sample(['cupboard', 'chest'], 1)"
  start:
    - "at('cupboard', 'kitchen')"
    - "at('chest', 'living room')"
    - "at('toy box', 'living room')"
    - "in('torch', hiding[0])"
    - "at('bread', 'kitchen')"
instruction: "bring me the torch"
goal: "at('torch', 'hall') and held == none"
max_steps: 20
