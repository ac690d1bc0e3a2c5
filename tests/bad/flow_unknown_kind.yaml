extends: ./support/good_task.yaml
name: flow_unknown_kind
flow: |
  say greeting
  say instruction
  end stop
