extends: ./support/kitchen_task.yaml
name: bad_location
scene:
  start:
    - "all o in sodas: at(o, 'tabel')"
