kind: format
extends: ./sim_format.yaml
name: unbound_slot
kinds:
  success:
    pattern: 'Successful action: {okay:bool(True, False)}'
