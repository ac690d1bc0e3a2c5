# An attribute is read as a function of the object (`size(d)`): one named
# `kind` would hide the built-in `kind(o)`.
kind: env
extends: ../fixtures/counter/hanoi.yaml
name: attribute_name_clash
vocabulary:
  objects:
    huge disc: {kind: disc, attributes: {size: 4, kind: 2}}
