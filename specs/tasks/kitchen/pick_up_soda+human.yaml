# pick_up_soda with human feedback (listing 4): the planner may ask; a scripted human answers.
kind: task
extends: ./pick_up_soda.yaml
name: pick_up_soda+human
format: ../../formats/kitchen_human.yaml
feedback: [human]
human:
  answers:
    - "Any soda is fine."
  default_answer: "Yes."
