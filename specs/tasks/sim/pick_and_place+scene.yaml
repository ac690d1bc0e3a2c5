# pick_and_place with the paper's "IM Object + Scene" feedback.
kind: task
extends: ./pick_and_place.yaml
name: pick_and_place+scene
feedback: [objects, scene]
