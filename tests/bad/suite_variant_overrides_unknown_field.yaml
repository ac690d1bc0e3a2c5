kind: suite
name: suite_variant_overrides_unknown_field
families:
  kitchen: [./support/kitchen_task.yaml]
variants:
  noisy:
    overrides:
      perception:
        success: {false_negatve: 0.3}
seeds: 2
