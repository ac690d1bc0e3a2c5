# Names a line cannot hold: a newline, a NUL, an ANSI escape.
kind: env
extends: ../../specs/envs/kitchen.yaml
name: vocab_name_control
vocabulary:
  objects:
    "salt\nshaker": {categories: [condiment]}
    "nul\0byte": {categories: [condiment]}
    "\e[31mred pepper": {categories: [condiment]}
