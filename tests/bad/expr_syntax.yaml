extends: ./support/good_task.yaml
name: bad_goal
goal: "on(pick, "
