extends: ./support/kitchen_task.yaml
name: literal_unknown_object
goal: "held == 'sprit'"
