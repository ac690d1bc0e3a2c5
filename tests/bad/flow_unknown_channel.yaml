extends: ./support/good_task.yaml
name: flow_unknown_channel
flow: |
  say instruction
  repeat at most 3 {
    plan action
    act
    feedback sucess
  }
  end max_steps
