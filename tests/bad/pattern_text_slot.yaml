extends: ./support/sim_format.yaml
name: bad_pattern
kinds:
  instruction:
    pattern: 'Human: {text}'
