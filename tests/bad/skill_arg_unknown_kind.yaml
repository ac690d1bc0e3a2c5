kind: env
extends: ../fixtures/warehouse/warehouse.yaml
name: bad_warehouse
skills:
  lift: {pallet: palett}
