# matching_bowls with the paper's "IM Object + Success" feedback.
kind: task
extends: ./matching_bowls.yaml
name: matching_bowls+success
feedback: [objects, success]
