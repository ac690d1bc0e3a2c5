kind: suite
name: suite_variant_planner_bad_value
planner: ../../specs/planners/text_feedback.yaml
families:
  kitchen: [./support/kitchen_task.yaml]
variants:
  no_budget:
    planner: {search: {budget_states: 0}}
  words:
    planner: {search: {budget_s: soon}}
seeds: 2
