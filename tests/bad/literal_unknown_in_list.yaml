extends: ./support/kitchen_task.yaml
name: literal_unknown_in_list
goal: "held in ['coke', 'sprit']"
