# Planner fields a text_feedback planner does not have or a variant cannot set.
kind: suite
name: suite_variant_planner_fields
planner: ../../specs/planners/text_feedback.yaml
families:
  kitchen: [./support/kitchen_task.yaml]
variants:
  warm:
    planner: {temperature: 0.7}
  misspelt:
    planner: {serch: {budget_states: 10}}
  renamed:
    planner: {type: oracle}
seeds: 2
