# The textworld format with a CookingWorld episode as its few-shot prefix.
kind: format
extends: textworld.yaml
name: textworld_cooking
prefix: ../../prompts/textworld_cooking.txt
