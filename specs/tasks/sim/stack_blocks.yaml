# Seen task (name reconstructed): stack every block into one tower.
# Object feedback only; stack_blocks+success.yaml and stack_blocks+scene.yaml vary it.
kind: task
name: stack_blocks
env: ../../envs/tabletop_sim.yaml
format: ../../formats/tabletop_sim.yaml
feedback: [objects]
scene:
  draw:
    blocks: "sample(of_kind('block'), 2, 4)"
    bowls: "sample(of_kind('bowl'), 0, 2)"
instruction: "Stack all the blocks."
goal: "stacked(blocks)"
max_steps: 12
