# Unseen task: put every block on a bowl of another color.
# Object feedback only; mismatched_bowls+success.yaml and mismatched_bowls+scene.yaml vary it.
kind: task
name: mismatched_bowls
env: ../../envs/tabletop_sim.yaml
format: ../../formats/tabletop_sim.yaml
feedback: [objects]
scene:
  draw:
    blocks: "sample(of_kind('block'), 2, 3)"
    bowls: "colored('bowl', colors_of(blocks))"
instruction: "Put all the blocks on the bowls with mismatched colors."
goal: "all b in blocks: any k in bowls: color(k) != color(b) and in(b, k)"
max_steps: 12
