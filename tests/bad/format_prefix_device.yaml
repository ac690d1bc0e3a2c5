kind: format
extends: ../../specs/formats/kitchen.yaml
name: format_prefix_device
prefix: /dev/zero
