kind: task
extends: ../fixtures/warehouse/tasks/shelve_pallet.yaml
name: bad_color_draw
scene:
  draw:
    paint: "sample(colors, 1)"
