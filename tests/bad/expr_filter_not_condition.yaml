# A filter's condition must be true or false: a color keeps every item.
extends: ./support/good_task.yaml
name: filter_not_condition
goal: "count([b in blocks if color(b)]) == 1"
