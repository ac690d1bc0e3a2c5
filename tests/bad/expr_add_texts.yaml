# `+` on two texts passes no type check: it would fail at run time.
extends: ./support/good_task.yaml
name: add_texts
goal: "color(pick) + 'ish' == 'redish'"
