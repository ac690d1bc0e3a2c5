# Table 3, mobile family: "can you throw away the soda on the table".
kind: task
name: throw_away_soda
env: ../../envs/kitchen.yaml
format: ../../formats/kitchen.yaml
feedback: [success, scene]
scene:
  draw:
    soda: "sample(in_category('soda'), 1)"
    others: "sample(objects - in_category('soda'), 2, 4)"
  start:
    - "all o in soda: at(o, 'table')"
    - "all o in others: at(o, choice(['far counter', 'near counter', 'table']))"
instruction: "can you throw away the soda on the table"
goal: "all o in soda: at(o, 'trash can')"
max_steps: 20
