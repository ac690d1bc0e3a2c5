kind: task
extends: ./extends_cycle_a.yaml
name: b
