extends: ./support/kitchen_task.yaml
name: bad_draw
scene:
  draw:
    sodas: "['cokee', 'sprite']"
