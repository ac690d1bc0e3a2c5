extends: ./support/good_task.yaml
name: template_unknown_filter
instruction: "Pick up the {{ pick | upper2 }} and place it on the {{ place }}."
