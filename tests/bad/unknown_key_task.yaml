extends: ./support/good_task.yaml
name: typo
instructions: "Stack all the blocks."
