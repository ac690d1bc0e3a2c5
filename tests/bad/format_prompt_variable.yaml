extends: ./support/sim_format.yaml
name: bad_prompt
prompt: "{{ prefix }}{{ histroy }}{{ cue }}"
