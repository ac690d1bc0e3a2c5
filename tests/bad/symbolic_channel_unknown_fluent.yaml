kind: env
extends: ../../specs/envs/household.yaml
name: bad_household
perception:
  channels:
    doors: {locked: "locked_doors"}
