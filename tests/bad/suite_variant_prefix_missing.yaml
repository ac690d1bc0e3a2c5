kind: suite
name: suite_variant_prefix_missing
families:
  kitchen: [./support/kitchen_task.yaml]
variants:
  no_examples: {prefix: none}
  other_examples: {prefix: ./support/bad_prefx.txt}
seeds: 2
