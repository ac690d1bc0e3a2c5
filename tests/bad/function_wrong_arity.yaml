# `free` takes one shelf.
kind: env
extends: ../fixtures/aisles/aisles.yaml
name: function_wrong_arity
perception:
  channels:
    stock:
      room: "free('shelf a', 'shelf b')"
