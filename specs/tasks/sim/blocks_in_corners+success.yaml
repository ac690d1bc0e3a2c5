# blocks_in_corners with the paper's "IM Object + Success" feedback.
kind: task
extends: ./blocks_in_corners.yaml
name: blocks_in_corners+success
feedback: [objects, success]
