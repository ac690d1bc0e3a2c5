kind: task
name: no_goal
env: ../../specs/envs/tabletop_sim.yaml
format: ../../specs/formats/tabletop_sim.yaml
instruction: "Stack all the blocks."
max_steps: 5
