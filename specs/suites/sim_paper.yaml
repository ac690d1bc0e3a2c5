# Table 1 of the paper: the 8 simulated tabletop tasks under the three
# feedback conditions (object only; object + success; object + scene), 50
# seeds each, with the env's test-time disturbances. The planner sees only
# the prompt, so feedback decides how well it recovers.
kind: suite
name: sim_paper
description: Simulated tabletop, table 1 structure.
planner: ../planners/text_feedback.yaml
seeds: 50
families:
  pick_and_place:
    - ../tasks/sim/pick_and_place.yaml
  stack_blocks:
    - ../tasks/sim/stack_blocks.yaml
  blocks_on_location:
    - ../tasks/sim/blocks_on_location.yaml
  blocks_in_bowl:
    - ../tasks/sim/blocks_in_bowl.yaml
  matching_bowls:
    - ../tasks/sim/matching_bowls.yaml
  mismatched_bowls:
    - ../tasks/sim/mismatched_bowls.yaml
  stack_on_location:
    - ../tasks/sim/stack_on_location.yaml
  blocks_in_corners:
    - ../tasks/sim/blocks_in_corners.yaml
variants:
  object:
    feedback: [objects]
  object+success:
    feedback: [objects, success]
  object+scene:
    feedback: [objects, scene]
