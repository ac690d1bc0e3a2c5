kind: suite
name: suite_variant_prefix_not_text
families:
  kitchen: [./support/kitchen_task.yaml]
variants:
  two_files: {prefix: [./a.txt, ./b.txt]}
seeds: 2
