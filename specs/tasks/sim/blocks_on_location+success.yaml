# blocks_on_location with the paper's "IM Object + Success" feedback.
kind: task
extends: ./blocks_on_location.yaml
name: blocks_on_location+success
feedback: [objects, success]
