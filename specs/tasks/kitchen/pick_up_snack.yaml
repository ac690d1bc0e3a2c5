# Table 3, manipulation family: "pick up a snack".
kind: task
name: pick_up_snack
env: ../../envs/kitchen.yaml
format: ../../formats/kitchen.yaml
feedback: [success, scene]
scene:
  draw:
    snacks: "sample(in_category('snack'), 1, 2)"
    others: "sample(objects - in_category('snack'), 2, 4)"
  start:
    - "all o in snacks + others: at(o, choice(['far counter', 'near counter', 'table']))"
instruction: "pick up a snack"
goal: "held != none and is(held, 'snack')"
max_steps: 20
