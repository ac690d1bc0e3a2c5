extends: ./support/kitchen_task.yaml
name: bad_fact
scene:
  start:
    - "held == none"
