# A kitchen whose names do not read back through the kitchen format: the
# scene lists names joined by ", " and the success feedback begins with
# "[success:".
kind: task
extends: ./support/kitchen_task.yaml
name: vocab_name_separator
env: ./support/kitchen_salt_env.yaml
