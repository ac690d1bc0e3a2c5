kind: env
extends: ../fixtures/forklift/warehouse.yaml
name: bad_warehouse
skills:
  lift: {pallet: palett}
