kind: task
extends: ./extends_cycle_b.yaml
name: a
