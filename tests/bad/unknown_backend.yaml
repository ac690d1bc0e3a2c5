kind: env
name: nowhere
backend: tabeltop
vocabulary: {}
skills: {}
