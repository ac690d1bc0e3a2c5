# Table 3, drawers family: "put a coke in the top drawer".
kind: task
name: coke_in_top_drawer
env: ../../envs/kitchen.yaml
format: ../../formats/kitchen.yaml
feedback: [success, scene]
scene:
  draw:
    coke: "['coke']"
    others: "sample(objects - ['coke'], 2, 4)"
  start:
    - "all o in coke + others: at(o, choice(['far counter', 'table']))"
instruction: "put a coke in the top drawer"
goal: "all o in coke: in(o, 'top drawer')"
max_steps: 20
