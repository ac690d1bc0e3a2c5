extends: ./support/good_task.yaml
name: bad_type
max_steps: many
