extends: ./support/good_task.yaml
name: bad_goal
goal: "all b in blokcs: on(b, place)"
