# blocks_in_bowl with the paper's "IM Object + Scene" feedback.
kind: task
extends: ./blocks_in_bowl.yaml
name: blocks_in_bowl+scene
feedback: [objects, scene]
