# `planning: {ties: ...}` takes per_skill (the default) or across_skills.
kind: env
extends: ../../specs/envs/kitchen.yaml
name: planning_ties_unknown
planning: {ties: fewest}
