# `first` of an empty list is none, and an effect needs a name: a rule
# that puts "the first pallet on shelf a" back at the dock must say what
# happens when there is none.
kind: env
extends: ../fixtures/warehouse/warehouse.yaml
name: first_unguarded
policy:
  disturbances:
    - after: [drive]
      rate: 0.1
      effects: ["put first([p in pallets if stored(p, 'shelf a')]) at 'dock'"]
      says: a pallet fell off shelf a
