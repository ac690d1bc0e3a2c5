extends: ./support/good_task.yaml
name: dup
max_steps: 4
max_steps: 5
