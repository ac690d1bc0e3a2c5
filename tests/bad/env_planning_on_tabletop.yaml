# `planning:` tunes the built-in planner on a symbolic env's declared model.
kind: env
extends: ../../specs/envs/tabletop_sim.yaml
name: planning_on_tabletop
planning: {ties: across_skills}
