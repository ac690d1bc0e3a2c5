# Unseen task: put every block in the bowl of its own color.
# Object feedback only; matching_bowls+success.yaml and matching_bowls+scene.yaml vary it.
kind: task
name: matching_bowls
env: ../../envs/tabletop_sim.yaml
format: ../../formats/tabletop_sim.yaml
feedback: [objects]
scene:
  draw:
    blocks: "sample(of_kind('block'), 1, 3)"
    bowls: "colored('bowl', colors_of(blocks)) + sample(of_kind('bowl') - colored('bowl', colors_of(blocks)), 0, 1)"
instruction: "Put all the blocks in the bowls with matching colors."
goal: "all b in blocks: in(b, bowl(color(b)))"
max_steps: 12
