extends: ./support/good_task.yaml
name: flow_expr_syntax
flow: |
  say instruction
  repeat at most 3 {
    plan action
    stop if action.form == 
    act
  }
  end max_steps
