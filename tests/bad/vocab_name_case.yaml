# Two names equal but for case: `==` compares without case, so a goal
# naming one could never be told from the other.
kind: env
extends: ../../specs/envs/kitchen.yaml
name: vocab_name_case
vocabulary:
  objects:
    Coke: {categories: [drink, soda]}
