kind: suite
name: suite_variant_breaks_task
families:
  kitchen: [./support/kitchen_task.yaml]
variants:
  plain: {}
  with_objects: {feedback: [success, objects]}
seeds: 2
