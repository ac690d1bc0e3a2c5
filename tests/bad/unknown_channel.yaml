extends: ./support/good_task.yaml
name: bad_channel
feedback: [objects, succes]
