# A kitchen task with three target objects (the one ISSUES.md timed at 5-13 s
# an episode): every soda on the table goes into the trash.
kind: task
name: three_sodas_in_trash
env: ../../specs/envs/kitchen.yaml
format: ../../specs/formats/kitchen.yaml
feedback: [success, scene]
overrides:
  policy:
    failure_rate: {}
    disturbances: []
scene:
  draw:
    sodas: "sample(in_category('soda'), 3)"
    others: "sample(objects - in_category('soda'), 2)"
  start:
    - "all o in sodas: at(o, 'table')"
    - "all o in others: at(o, choice(['far counter', 'near counter']))"
instruction: "put all the sodas on the table in the trash"
goal: "all o in sodas: at(o, 'trash can')"
max_steps: 30
