extends: ./support/good_task.yaml
name: bad_goal
goal: "ontop(pick, place)"
