# mismatched_bowls with the paper's "IM Object + Scene" feedback.
kind: task
extends: ./mismatched_bowls.yaml
name: mismatched_bowls+scene
feedback: [objects, scene]
