# The kitchen with objects whose names hold the feedback's list separator
# and the opening of the inline success feedback.
kind: env
extends: ../../../specs/envs/kitchen.yaml
name: kitchen_salt
vocabulary:
  objects:
    "salt, pepper": {categories: [condiment]}
    "jar[success: no": {categories: [condiment]}
