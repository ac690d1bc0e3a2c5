# `<` orders numbers; a color is a name.
extends: ./support/good_task.yaml
name: order_not_numbers
goal: "on(pick, place) and color(pick) < 'red'"
