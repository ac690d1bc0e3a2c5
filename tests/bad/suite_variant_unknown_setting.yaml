kind: suite
name: suite_variant_unknown_setting
families:
  kitchen: [./support/kitchen_task.yaml]
variants:
  no_examples: {prefx: none}
seeds: 2
