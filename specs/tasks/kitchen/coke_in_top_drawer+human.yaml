# coke_in_top_drawer with human feedback (listing 4): the planner may ask; a scripted human answers.
kind: task
extends: ./coke_in_top_drawer.yaml
name: coke_in_top_drawer+human
format: ../../formats/kitchen_human.yaml
feedback: [human]
human:
  answers:
    - "Yes, the top one."
  default_answer: "Yes."
