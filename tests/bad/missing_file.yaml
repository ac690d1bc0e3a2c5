extends: ./support/good_task.yaml
name: no_env
env: ../nowhere/env.yaml
