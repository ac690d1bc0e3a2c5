# A filter ranges over a list; `held` is one object (or none), so the
# channel line could never be rendered.
kind: env
extends: ../fixtures/warehouse/warehouse.yaml
name: filter_not_a_list
perception:
  channels:
    shelves:
      front: "[p in held if stored(p, 'shelf a')]"
