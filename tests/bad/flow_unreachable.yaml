extends: ./support/good_task.yaml
name: flow_unreachable
flow: |
  say instruction
  end stop
  plan action
  end max_steps
