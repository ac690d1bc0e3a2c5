# The same task name as ../kitchen_task.yaml, in another folder.
kind: task
extends: ../kitchen_task.yaml
goal: "held != none"
