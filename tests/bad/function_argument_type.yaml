# `free` takes a location, and `held` is an object.
kind: env
extends: ../fixtures/aisles/aisles.yaml
name: function_argument_type
perception:
  channels:
    stock:
      room: "free(held)"
