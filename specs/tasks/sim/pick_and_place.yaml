# Seen task: pick up a block and place it on a bowl or a location.
# Object feedback only; pick_and_place+success.yaml and pick_and_place+scene.yaml vary it.
kind: task
name: pick_and_place
env: ../../envs/tabletop_sim.yaml
format: ../../formats/tabletop_sim.yaml
feedback: [objects]
scene:
  draw:
    blocks: "sample(of_kind('block'), 1, 4)"
    bowls: "sample(of_kind('bowl'), 1, 3)"
slots:
  pick: "choice(blocks)"
  place: "choice(bowls + locations)"
instruction: "Pick up the {{ pick }} and place it on the {{ place }}."
goal: "on(pick, place)"
max_steps: 10
