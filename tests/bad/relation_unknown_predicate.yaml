# The ReAct fixture format relates sub-goals with `tops`, which only its
# own env defines; on the plain sim tabletop the relation names nothing.
kind: task
extends: ../fixtures/react/stack.yaml
name: relation_unknown_predicate
env: ../../specs/envs/tabletop_sim.yaml
