# stack_blocks with the paper's "IM Object + Scene" feedback.
kind: task
extends: ./stack_blocks.yaml
name: stack_blocks+scene
feedback: [objects, scene]
