# Overrides that load but name a skill the env lacks and a rate that is no
# probability: each reported at its place in the suite.
kind: suite
name: suite_variant_overrides_bad_values
families:
  kitchen: [./support/kitchen_task.yaml]
variants:
  clumsy:
    overrides:
      policy:
        failure_rate: {pick_upp: 0.2}
  careless:
    overrides:
      policy:
        failure_rate: {pick_up: 1.5}
seeds: 2
