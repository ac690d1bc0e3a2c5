extends: ./support/good_task.yaml
name: flow_unknown_form
flow: |
  say instruction
  repeat at most 3 {
    plan action
    stop if action.form == "doen"
    act
  }
  end max_steps
