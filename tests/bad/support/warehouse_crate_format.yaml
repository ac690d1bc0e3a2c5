kind: format
extends: ../../fixtures/warehouse/warehouse_format.yaml
name: warehouse_crate_prefix
prefix: warehouse_crate_prefix.txt
