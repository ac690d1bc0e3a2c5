# Seen task (name reconstructed): put every block on a corner or side.
# Object feedback only; blocks_on_location+success.yaml and blocks_on_location+scene.yaml vary it.
kind: task
name: blocks_on_location
env: ../../envs/tabletop_sim.yaml
format: ../../formats/tabletop_sim.yaml
feedback: [objects]
scene:
  draw:
    blocks: "sample(of_kind('block'), 1, 4)"
    bowls: "sample(of_kind('bowl'), 0, 2)"
slots:
  place: "choice(tagged('corner') + tagged('side'))"
instruction: "Put all the blocks on the {{ place }}."
goal: "all b in blocks: at(b, place)"
max_steps: 12
