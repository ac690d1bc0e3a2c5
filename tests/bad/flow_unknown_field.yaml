extends: ./support/good_task.yaml
name: flow_unknown_field
flow: |
  say instruction
  repeat at most 3 {
    plan action
    stop if action.skil == "done"
    act
  }
  end max_steps
