# The declared household: three tasks, without feedback and with success,
# room and scene feedback.
kind: suite
name: household
description: Household (symbolic backend), 3 tasks x 2 feedback conditions.
planner: ../planners/text_feedback.yaml
seeds: 20
families:
  fetch:
    - ../tasks/household/fetch_the_apple.yaml
    - ../tasks/household/find_the_torch.yaml
  tidy:
    - ../tasks/household/box_the_toys.yaml
variants:
  no_feedback:
    feedback: []
  success+room+scene:
    feedback: [success, room, scene]
