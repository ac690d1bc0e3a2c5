# Real tabletop block stacking (A.2): three 4 cm cubes, two already stacked,
# so the bottom one starts hidden from the top-down camera.
kind: task
name: block_stacking
env: ../../envs/tabletop_real.yaml
format: ../../formats/tabletop_real.yaml
feedback: [objects, success]
scene:
  draw:
    blocks: "sample(of_kind('block'), 3)"
  start:
    - "on(blocks[1], blocks[0])"
instruction: "Stack all the blocks."
goal: "stacked(blocks)"
max_steps: 10
