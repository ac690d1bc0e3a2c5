# blocks_on_location with the paper's "IM Object + Scene" feedback.
kind: task
extends: ./blocks_on_location.yaml
name: blocks_on_location+scene
feedback: [objects, scene]
