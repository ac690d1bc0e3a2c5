extends: ./support/kitchen_task.yaml
name: bad_category
goal: "is(held, 'sodda')"
