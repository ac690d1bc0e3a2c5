extends: ./support/good_task.yaml
name: sample_range
scene:
  draw:
    blocks: "sample(of_kind('block'), 3, 1)"
