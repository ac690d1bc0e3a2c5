# throw_away_soda with human feedback (listing 4): the planner may ask; a scripted human answers.
kind: task
extends: ./throw_away_soda.yaml
name: throw_away_soda+human
format: ../../formats/kitchen_human.yaml
feedback: [human]
human:
  answers:
    - "Yes, the one on the table."
  default_answer: "Yes."
