extends: ./support/good_task.yaml
name: bad_cue
format: ./support/format_cue.yaml
