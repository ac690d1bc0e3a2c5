# Table 2 of the paper: the real tabletop tasks (block stacking, object
# sorting), simulated, under its four conditions: no feedback, object, success,
# object + success. 10 runs each in the paper; 20 seeds here.
kind: suite
name: real_paper
description: Real tabletop, simulated; table 2 structure.
planner: ../planners/text_feedback.yaml
seeds: 20
families:
  block_stacking:
    - ../tasks/real/block_stacking.yaml
  object_sorting:
    - ../tasks/real/object_sorting.yaml
variants:
  none:
    feedback: []
  object:
    feedback: [objects]
  success:
    feedback: [success]
  object+success:
    feedback: [objects, success]
