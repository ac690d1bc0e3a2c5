# A function may not take the name of a predicate of the env.
kind: env
extends: ../fixtures/aisles/aisles.yaml
name: function_name_clash
functions:
  stored:
    params: {s: location}
    returns: int
    def: "2 - free(s)"
