# The smallest slice for SayCan-style scoring with a real model (README,
# "Real LLM"): scoring asks the server once per candidate line, 28-50 of them
# a step, so one kitchen and one sim task, without and with success feedback,
# one seed.
kind: suite
name: saycan_llm
description: One kitchen and one sim task x no / success feedback, for scoring planners.
planner: ../planners/smollm2_saycan.yaml
seeds: 1
families:
  kitchen:
    - ../tasks/kitchen/pick_up_soda.yaml
  sim:
    - ../tasks/sim/pick_and_place.yaml
variants:
  none:
    feedback: []
  success:
    feedback: [success]
