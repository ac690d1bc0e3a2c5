# Table 3, drawers family: "leave the top drawer open".
kind: task
name: leave_top_drawer_open
env: ../../envs/kitchen.yaml
format: ../../formats/kitchen.yaml
feedback: [success, scene]
scene:
  draw:
    others: "sample(objects, 2, 4)"
  start:
    - "all o in others: at(o, choice(['far counter', 'near counter', 'table']))"
instruction: "leave the top drawer open"
goal: "open('top drawer')"
max_steps: 20
