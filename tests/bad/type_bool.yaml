extends: ./support/sim_format.yaml
name: bad_bool
kinds:
  success:
    pattern: 'Successful action: {ok:bool(True, False)}'
    inline: yes
