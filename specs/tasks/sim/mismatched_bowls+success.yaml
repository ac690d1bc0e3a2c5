# mismatched_bowls with the paper's "IM Object + Success" feedback.
kind: task
extends: ./mismatched_bowls.yaml
name: mismatched_bowls+success
feedback: [objects, success]
