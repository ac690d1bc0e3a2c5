# pick_and_place with the paper's "IM Object + Success" feedback.
kind: task
extends: ./pick_and_place.yaml
name: pick_and_place+success
feedback: [objects, success]
