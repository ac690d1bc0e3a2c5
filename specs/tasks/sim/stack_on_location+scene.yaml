# stack_on_location with the paper's "IM Object + Scene" feedback.
kind: task
extends: ./stack_on_location.yaml
name: stack_on_location+scene
feedback: [objects, scene]
