# A task that compiles; bad specs extend it and break one thing.
kind: task
name: good
env: ../../../specs/envs/tabletop_sim.yaml
format: ../../../specs/formats/tabletop_sim.yaml
feedback: [objects]
scene:
  draw:
    blocks: "sample(of_kind('block'), 1, 3)"
    bowls: "sample(of_kind('bowl'), 1, 2)"
slots:
  pick: "choice(blocks)"
  place: "choice(bowls)"
instruction: "Pick up the {{ pick }} and place it on the {{ place }}."
goal: "on(pick, place)"
max_steps: 5
