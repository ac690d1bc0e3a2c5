# A prefix written for the sim format, under the kitchen task's format.
kind: suite
name: suite_variant_prefix_other_format
families:
  kitchen: [./support/kitchen_task.yaml]
variants:
  sim_examples: {prefix: ./support/bad_prefix.txt}
seeds: 2
