# Table 3, manipulation family: "pick up the jalapeno or kettle chips".
kind: task
name: pick_up_jalapeno_or_kettle_chips
env: ../../envs/kitchen.yaml
format: ../../formats/kitchen.yaml
feedback: [success, scene]
scene:
  draw:
    chips: "sample(['jalapeno chips', 'kettle chips'], 1, 2)"
    others: "sample(objects - ['jalapeno chips', 'kettle chips'], 2, 4)"
  start:
    - "all o in chips + others: at(o, choice(['far counter', 'near counter', 'table']))"
instruction: "pick up the jalapeno or kettle chips"
goal: "held in ['jalapeno chips', 'kettle chips']"
max_steps: 20
