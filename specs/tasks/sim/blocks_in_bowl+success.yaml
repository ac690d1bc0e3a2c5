# blocks_in_bowl with the paper's "IM Object + Success" feedback.
kind: task
extends: ./blocks_in_bowl.yaml
name: blocks_in_bowl+success
feedback: [objects, success]
