extends: ./support/good_task.yaml
name: flow_loop_product
flow: |
  say instruction
  repeat at most 1000 {
    repeat at most 1000 {
      repeat at most 40 {
        plan action
        act
      }
    }
  }
  end max_steps
