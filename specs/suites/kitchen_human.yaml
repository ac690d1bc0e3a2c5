# The kitchen instructions with human feedback (listing 4): the planner may
# ask, a scripted human answers, and the human may interject.
kind: suite
name: kitchen_human
description: Kitchen with human feedback.
planner: ../planners/text_feedback.yaml
seeds: 10
families:
  manipulation:
    - ../tasks/kitchen/pick_up_soda+human.yaml
    - ../tasks/kitchen/pick_up_jalapeno_or_kettle_chips+human.yaml
    - ../tasks/kitchen/pick_up_snack+human.yaml
    - ../tasks/kitchen/pick_up_caffeinated_drink+human.yaml
  mobile:
    - ../tasks/kitchen/throw_away_soda+human.yaml
    - ../tasks/kitchen/spilled_coke+human.yaml
  drawers:
    - ../tasks/kitchen/leave_top_drawer_open+human.yaml
    - ../tasks/kitchen/coke_in_top_drawer+human.yaml
variants:
  human:
    feedback: [human]
    disturbances: false
  human+disturbed:
    feedback: [human]
    disturbances: true
