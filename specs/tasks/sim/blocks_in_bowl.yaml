# Seen task: put every block in one bowl.
# Object feedback only; blocks_in_bowl+success.yaml and blocks_in_bowl+scene.yaml vary it.
kind: task
name: blocks_in_bowl
env: ../../envs/tabletop_sim.yaml
format: ../../formats/tabletop_sim.yaml
feedback: [objects]
scene:
  draw:
    blocks: "sample(of_kind('block'), 1, 4)"
    bowls: "sample(of_kind('bowl'), 1, 3)"
slots:
  bowl: "choice(bowls)"
instruction: "Put all the blocks in the {{ bowl }}."
goal: "all b in blocks: in(b, bowl)"
max_steps: 12
