# Table 3, manipulation family: "pick up a caffeinated drink".
kind: task
name: pick_up_caffeinated_drink
env: ../../envs/kitchen.yaml
format: ../../formats/kitchen.yaml
feedback: [success, scene]
scene:
  draw:
    drinks: "sample(in_category('caffeinated'), 1, 2)"
    others: "sample(objects - in_category('caffeinated'), 2, 4)"
  start:
    - "all o in drinks + others: at(o, choice(['far counter', 'near counter', 'table']))"
instruction: "pick up a caffeinated drink"
goal: "held != none and is(held, 'caffeinated')"
max_steps: 20
