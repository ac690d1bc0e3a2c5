kind: suite
name: suite_seeds_range
families:
  kitchen: [./support/kitchen_task.yaml]
seeds: 4294967295
