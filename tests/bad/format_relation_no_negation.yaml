# A relation the thought cannot negate: no ` is ` and no `negated:`.
extends: ./support/sim_format.yaml
name: sits_on_top
relations:
  - {predicate: on, pattern: '{a:object} sits on top of {b:object}.'}
