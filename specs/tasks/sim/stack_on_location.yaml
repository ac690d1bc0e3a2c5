# Unseen task: stack every block into one tower on a corner or side.
# Object feedback only; stack_on_location+success.yaml and stack_on_location+scene.yaml vary it.
kind: task
name: stack_on_location
env: ../../envs/tabletop_sim.yaml
format: ../../formats/tabletop_sim.yaml
feedback: [objects]
scene:
  draw:
    blocks: "sample(of_kind('block'), 2, 4)"
    bowls: "sample(of_kind('bowl'), 0, 2)"
slots:
  place: "choice(tagged('corner') + tagged('side'))"
instruction: "Stack all the blocks on the {{ place }}."
goal: "stacked(blocks) and at(bottom(blocks), place)"
max_steps: 14
