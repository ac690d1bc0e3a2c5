extends: ./support/kitchen_task.yaml
name: plan_inline
flow: |
  say instruction
  repeat at most 3 {
    plan success
  }
  end max_steps
