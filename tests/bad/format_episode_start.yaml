extends: ./support/sim_format.yaml
name: bad_start
episode_start: instrction
