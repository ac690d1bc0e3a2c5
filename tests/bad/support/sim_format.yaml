# The sim format without its prefix; bad formats extend it.
kind: format
extends: ../../../specs/formats/tabletop_sim.yaml
name: sim_no_prefix
prefix: ~
