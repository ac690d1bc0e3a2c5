extends: ./support/good_task.yaml
name: goal_list_not_boolean
goal: "blocks"
