kind: format
extends: ../../fixtures/forklift/warehouse_format.yaml
name: warehouse_crate_prefix
prefix: warehouse_crate_prefix.txt
