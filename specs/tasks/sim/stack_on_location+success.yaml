# stack_on_location with the paper's "IM Object + Success" feedback.
kind: task
extends: ./stack_on_location.yaml
name: stack_on_location+success
feedback: [objects, success]
