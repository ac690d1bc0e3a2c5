extends: ./support/good_task.yaml
name: bad_template
instruction: "Pick up the {{ pick "
