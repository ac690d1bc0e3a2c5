extends: ./support/sim_format.yaml
name: bad_pattern
kinds:
  success:
    pattern: 'Successful action: {ok:boolean(True, False)}'
