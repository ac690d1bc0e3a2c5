# pick_up_caffeinated_drink with human feedback (listing 4): the planner may ask; a scripted human answers.
kind: task
extends: ./pick_up_caffeinated_drink.yaml
name: pick_up_caffeinated_drink+human
format: ../../formats/kitchen_human.yaml
feedback: [human]
human:
  answers:
    - "Something with caffeine, please."
  default_answer: "Yes."
