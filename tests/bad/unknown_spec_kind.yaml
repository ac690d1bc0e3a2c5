kind: taks
name: what
