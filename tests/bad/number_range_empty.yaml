# A range is [low, high] with low at most high.
kind: env
extends: ../fixtures/counter/depot.yaml
name: range_empty
numbers:
  moved: {range: [4, 0]}
