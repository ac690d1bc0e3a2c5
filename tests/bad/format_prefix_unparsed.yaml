kind: format
extends: ./support/format_bad_prefix.yaml
name: bad_prefix_user
