extends: ./support/good_task.yaml
name: bad_skill
format: ./support/format_bad_skill.yaml
