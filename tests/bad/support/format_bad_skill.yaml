kind: format
extends: ./sim_format.yaml
name: bad_skill
kinds:
  action:
    forms:
      pick_and_place: 'Pick the {pick:object} and place it on the {place:place}.'
