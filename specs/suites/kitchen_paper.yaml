# Table 3 of the paper: the 8 kitchen instructions in 3 families, each with
# and without adversarial disturbances, under the three feedback conditions
# (SayCan: none; IM Success; IM Object + Success). The planner sees only the
# prompt, so the feedback it is shown decides how well it recovers.
kind: suite
name: kitchen_paper
description: Kitchen mobile manipulation, table 3 structure.
planner: ../planners/text_feedback.yaml
seeds: 20
families:
  manipulation:
    - ../tasks/kitchen/pick_up_soda.yaml
    - ../tasks/kitchen/pick_up_jalapeno_or_kettle_chips.yaml
    - ../tasks/kitchen/pick_up_snack.yaml
    - ../tasks/kitchen/pick_up_caffeinated_drink.yaml
  mobile:
    - ../tasks/kitchen/throw_away_soda.yaml
    - ../tasks/kitchen/spilled_coke.yaml
  drawers:
    - ../tasks/kitchen/leave_top_drawer_open.yaml
    - ../tasks/kitchen/coke_in_top_drawer.yaml
variants:
  saycan:
    feedback: []
    disturbances: false
  im_success:
    feedback: [success]
    disturbances: false
  im_object_success:
    feedback: [success, scene]
    disturbances: false
  saycan+disturbed:
    feedback: []
    disturbances: true
  im_success+disturbed:
    feedback: [success]
    disturbances: true
  im_object_success+disturbed:
    feedback: [success, scene]
    disturbances: true
