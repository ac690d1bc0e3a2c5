# matching_bowls with the paper's "IM Object + Scene" feedback.
kind: task
extends: ./matching_bowls.yaml
name: matching_bowls+scene
feedback: [objects, scene]
