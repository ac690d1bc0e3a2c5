# stack_blocks with the paper's "IM Object + Success" feedback.
kind: task
extends: ./stack_blocks.yaml
name: stack_blocks+success
feedback: [objects, success]
