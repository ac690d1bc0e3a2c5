extends: ./support/good_task.yaml
name: draw_fact_function
scene:
  draw:
    stacked_pair: "on(blocks, bowls)"
