# A fact is true or false of names; an integer parameter passed `check`
# and then `add lifts_done(0)` failed when the episode started. An
# integer that changes is a number (`numbers:`).
kind: env
extends: ../fixtures/counter/depot.yaml
name: fact_int_parameter
facts:
  lifts_done: {n: int}
start:
  - "robot at 'dock'"
  - "add lifts_done(0)"
