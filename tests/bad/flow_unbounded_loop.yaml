extends: ./support/good_task.yaml
name: flow_unbounded_loop
flow: |
  say instruction
  repeat {
    plan action
    act
  }
  end max_steps
