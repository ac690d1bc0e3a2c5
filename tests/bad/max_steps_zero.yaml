extends: ./support/good_task.yaml
name: zero
max_steps: 0
