kind: task
name: broken
feedback: [objects, success
goal: "true"
