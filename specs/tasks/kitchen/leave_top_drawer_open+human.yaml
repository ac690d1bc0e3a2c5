# leave_top_drawer_open with human feedback (listing 4): the planner may ask; a scripted human answers.
kind: task
extends: ./leave_top_drawer_open.yaml
name: leave_top_drawer_open+human
format: ../../formats/kitchen_human.yaml
feedback: [human]
human:
  answers:
    - "Yes, leave it open."
  default_answer: "Yes."
