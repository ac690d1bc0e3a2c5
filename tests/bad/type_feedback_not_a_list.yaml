extends: ./support/good_task.yaml
name: bad_type
feedback: objects
