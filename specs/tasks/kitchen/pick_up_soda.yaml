# Table 3, manipulation family: "pick up a soda".
kind: task
name: pick_up_soda
env: ../../envs/kitchen.yaml
format: ../../formats/kitchen.yaml
feedback: [success, scene]
scene:
  draw:
    sodas: "sample(in_category('soda'), 1, 2)"
    others: "sample(objects - in_category('soda'), 2, 4)"
  start:
    - "all o in sodas + others: at(o, choice(['far counter', 'near counter', 'table']))"
instruction: "pick up a soda"
goal: "held != none and is(held, 'soda')"
max_steps: 20
