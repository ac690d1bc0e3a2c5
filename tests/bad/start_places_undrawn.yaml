extends: ./support/kitchen_task.yaml
name: bad_undrawn
scene:
  start:
    - "all o in sodas: at(o, 'table')"
    - "at('apple', 'far counter')"
