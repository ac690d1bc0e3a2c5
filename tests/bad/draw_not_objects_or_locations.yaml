kind: task
extends: ../fixtures/forklift/tasks/shelve_pallet.yaml
name: bad_color_draw
scene:
  draw:
    paint: "sample(colors, 1)"
