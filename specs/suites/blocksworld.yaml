# The declared blocksworld: three tasks, without feedback and with success
# and holding feedback.
kind: suite
name: blocksworld
description: Blocksworld (symbolic backend), 3 tasks x 2 feedback conditions.
planner: ../planners/text_feedback.yaml
seeds: 20
families:
  stack:
    - ../tasks/blocksworld/stack_three.yaml
    - ../tasks/blocksworld/reverse_tower.yaml
  unstack:
    - ../tasks/blocksworld/unstack_all.yaml
variants:
  no_feedback:
    feedback: []
  success+holding:
    feedback: [success, holding]
