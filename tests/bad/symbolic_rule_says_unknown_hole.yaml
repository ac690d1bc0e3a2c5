kind: env
extends: ../../specs/envs/kitchen.yaml
name: bad_says
policy:
  disturbances:
    - after: [pick_up]
      rate: 0.2
      effects: ["put object at robot"]
      says: "the {objcet} slipped out of the gripper"
      fails: true
