# A task name that would put its transcripts outside the run directory.
kind: task
extends: ./support/kitchen_task.yaml
name: "../../escaped"
