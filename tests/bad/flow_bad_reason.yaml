extends: ./support/good_task.yaml
name: flow_bad_reason
flow: |
  say instruction
  plan action
  end finished
