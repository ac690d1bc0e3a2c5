extends: ./support/good_task.yaml
name: unbound
feedback: [objects, success]
format: ./support/format_unbound.yaml
