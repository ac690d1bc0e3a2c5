# `first` takes a list; `pick` is one block.
extends: ./support/good_task.yaml
name: first_not_a_list
goal: "first(pick) == 'red block'"
