# blocks_in_corners with the paper's "IM Object + Scene" feedback.
kind: task
extends: ./blocks_in_corners.yaml
name: blocks_in_corners+scene
feedback: [objects, scene]
