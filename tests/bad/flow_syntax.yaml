extends: ./support/good_task.yaml
name: flow_syntax
flow: |
  feedback objects
  say instruction
  repaet at most 3 {
    plan action
  }
  end max_steps
