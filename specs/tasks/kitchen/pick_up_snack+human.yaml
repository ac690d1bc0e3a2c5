# pick_up_snack with human feedback (listing 4): the planner may ask; a scripted human answers.
kind: task
extends: ./pick_up_snack.yaml
name: pick_up_snack+human
format: ../../formats/kitchen_human.yaml
feedback: [human]
human:
  answers:
    - "Anything but fruit, please."
  default_answer: "Yes."
