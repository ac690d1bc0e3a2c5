kind: task
name: bad_predicate_call
env: ../../specs/envs/tabletop_sim.yaml
format: ../../specs/formats/tabletop_sim.yaml
feedback: [objects]
scene:
  draw:
    blocks: "sample(of_kind('block'), 2)"
instruction: "Clear the {{ blocks[0] }}."
goal: "clear(blocks[0], blocks[1])"
max_steps: 4
