kind: suite
name: suite_variant_env_params_symbolic
families:
  kitchen: [./support/kitchen_task.yaml]
variants:
  hard:
    env_params: {difficulty: 3}
seeds: 2
