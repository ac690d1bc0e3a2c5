# A real model's-size slice of table 3 (README, "Real LLM"): one instruction
# per family plus the drawer task, with adversarial disturbances, without
# feedback and with object + success feedback, 2 seeds.
kind: suite
name: kitchen_llm
description: Kitchen, 4 instructions x 2 feedback conditions, disturbed, for slow planners.
planner: ../planners/smollm2_completions.yaml
seeds: 2
families:
  manipulation:
    - ../tasks/kitchen/pick_up_soda.yaml
    - ../tasks/kitchen/pick_up_snack.yaml
  mobile:
    - ../tasks/kitchen/throw_away_soda.yaml
  drawers:
    - ../tasks/kitchen/coke_in_top_drawer.yaml
variants:
  saycan+disturbed:
    feedback: []
    disturbances: true
  im_object_success+disturbed:
    feedback: [success, scene]
    disturbances: true
