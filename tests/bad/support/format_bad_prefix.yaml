kind: format
extends: ./sim_format.yaml
name: bad_prefix
prefix: ./bad_prefix.txt
