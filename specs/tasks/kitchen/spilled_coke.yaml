# Table 3, mobile family: "I spilled my coke, can you bring me something to clean it up".
kind: task
name: spilled_coke
env: ../../envs/kitchen.yaml
format: ../../formats/kitchen.yaml
feedback: [success, scene]
scene:
  draw:
    cleaners: "in_category('cleaning')"
    others: "sample(objects - in_category('cleaning'), 2, 4)"
  start:
    - "all o in cleaners + others: at(o, choice(['far counter', 'near counter', 'table']))"
instruction: "I spilled my coke, can you bring me something to clean it up"
goal: "any o in cleaners: at(o, 'user') or (held == o and robot == 'user')"
max_steps: 20
