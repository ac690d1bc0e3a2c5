extends: ./support/good_task.yaml
name: flow_condition_not_boolean
flow: |
  say instruction
  repeat at most max_steps {
    plan action
    stop if 3
    act
  }
  end max_steps
