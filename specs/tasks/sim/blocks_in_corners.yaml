# Unseen task (name reconstructed): one block per corner.
# Object feedback only; blocks_in_corners+success.yaml and blocks_in_corners+scene.yaml vary it.
kind: task
name: blocks_in_corners
env: ../../envs/tabletop_sim.yaml
format: ../../formats/tabletop_sim.yaml
feedback: [objects]
scene:
  draw:
    blocks: "sample(of_kind('block'), 2, 4)"
    bowls: "sample(of_kind('bowl'), 0, 2)"
instruction: "Put all the blocks in different corners."
goal: "(all b in blocks: location_of(b) in tagged('corner')) and (all b in blocks: all d in blocks: b == d or location_of(b) != location_of(d))"
max_steps: 12
