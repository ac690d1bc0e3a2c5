extends: ./support/good_task.yaml
name: goal_not_boolean
goal: "3"
