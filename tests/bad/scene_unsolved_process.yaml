kind: task
extends: ../fixtures/process/guess.yaml
name: bad_unsolved
scene:
  unsolved: true
