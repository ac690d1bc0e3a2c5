# `!remove` as a list item: lists are replaced whole, there is no key to take out.
extends: ./support/sim_format.yaml
name: remove_in_list
stop: [!remove]
