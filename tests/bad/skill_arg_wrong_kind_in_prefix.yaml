kind: task
extends: ../fixtures/forklift/tasks/shelve_pallet.yaml
name: bad_crate_prefix
format: ./support/warehouse_crate_format.yaml
