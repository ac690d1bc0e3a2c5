extends: ./support/good_task.yaml
name: flow_no_end
flow: |
  say instruction
  repeat at most 3 {
    plan action
    act
  }
