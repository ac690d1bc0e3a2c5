extends: ./support/sim_format.yaml
name: typo
kinds:
  action:
    blank_befor: 2
