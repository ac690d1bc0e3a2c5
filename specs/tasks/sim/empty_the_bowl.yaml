# Not in the paper: a goal written with an env-defined predicate (`clear`,
# in specs/envs/tabletop_sim.yaml). The blocks start in the bowl.
kind: task
name: empty_the_bowl
env: ../../envs/tabletop_sim.yaml
format: ../../formats/tabletop_sim.yaml
feedback: [objects, success]
scene:
  draw:
    bowls: "sample(of_kind('bowl'), 1)"
    blocks: "sample(of_kind('block'), 2)"
  start:
    - "in(blocks[0], bowls[0])"
    - "in(blocks[1], bowls[0])"
instruction: "Take all the blocks out of the {{ bowls[0] }}."
goal: "clear(bowls[0])"
max_steps: 8
