# A real model's-size slice of table 1 (README, "Real LLM"): four of the
# eight tasks, object feedback only and object + success, 2 seeds.
kind: suite
name: sim_llm
description: Simulated tabletop, 4 tasks x 2 feedback conditions, for slow planners.
planner: ../planners/smollm2_completions.yaml
seeds: 2
families:
  pick_and_place:
    - ../tasks/sim/pick_and_place.yaml
  stack_blocks:
    - ../tasks/sim/stack_blocks.yaml
  blocks_in_bowl:
    - ../tasks/sim/blocks_in_bowl.yaml
  blocks_in_corners:
    - ../tasks/sim/blocks_in_corners.yaml
variants:
  object:
    feedback: [objects]
  object+success:
    feedback: [objects, success]
