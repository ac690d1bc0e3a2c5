extends: ./support/sim_format.yaml
name: bad_pattern
kinds:
  scene:
    pattern: 'Scene: done} [{done:list(", ")}]'
