# Real tabletop object sorting (A.2): three fruits and three bottles start
# cluttered on one plate; fruits go to a second plate, bottles to a third.
kind: task
name: object_sorting
env: ../../envs/tabletop_real.yaml
format: ../../formats/tabletop_real.yaml
feedback: [objects, success]
overrides:
  policy:
    pick_noise: {sigma: 0.007}
  perception:
    success: {xy_threshold: 0.10}
scene:
  draw:
    fruits: "of_kind('fruit')"
    bottles: "of_kind('bottle')"
    plates: "sample(of_kind('plate'), 3)"
  start:
    - "all o in fruits + bottles: on(o, plates[0])"
slots:
  fruit_plate: "plates[1]"
  bottle_plate: "plates[2]"
instruction: "Put all the fruits on the {{ fruit_plate }} and all the bottles on the {{ bottle_plate }}."
goal: "(all f in fruits: on(f, fruit_plate)) and (all b in bottles: on(b, bottle_plate))"
max_steps: 16
