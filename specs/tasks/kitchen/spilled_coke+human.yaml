# spilled_coke with human feedback (listing 4): the planner may ask; a scripted human answers.
kind: task
extends: ./spilled_coke.yaml
name: spilled_coke+human
format: ../../formats/kitchen_human.yaml
feedback: [human]
human:
  answers:
    - "A sponge would be great."
  default_answer: "Yes."
