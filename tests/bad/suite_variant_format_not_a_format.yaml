kind: suite
name: suite_variant_format_not_a_format
families:
  kitchen: [./support/kitchen_task.yaml]
variants:
  other: {format: ./support/good_task.yaml}
seeds: 2
