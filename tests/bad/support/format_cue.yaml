kind: format
extends: ./sim_format.yaml
name: bad_cue
kinds:
  action:
    cue: '{n:int}.'
