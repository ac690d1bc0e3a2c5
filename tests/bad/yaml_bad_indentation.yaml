kind: task
name: broken
  goal: true
max_steps: 3
