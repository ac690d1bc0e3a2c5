extends: ./support/sim_format.yaml
name: reserved
kinds:
  act:
    pattern: 'Acted.'
