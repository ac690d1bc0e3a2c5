# pick_up_jalapeno_or_kettle_chips with human feedback (listing 4): the planner may ask; a scripted human answers.
kind: task
extends: ./pick_up_jalapeno_or_kettle_chips.yaml
name: pick_up_jalapeno_or_kettle_chips+human
format: ../../formats/kitchen_human.yaml
feedback: [human]
human:
  answers:
    - "Either one is fine."
  default_answer: "Yes."
