extends: ./support/good_task.yaml
name: flow_zero_bound
flow: |
  say instruction
  repeat at most 0 {
    plan action
  }
  end max_steps
