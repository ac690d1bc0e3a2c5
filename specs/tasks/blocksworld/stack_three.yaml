# Three blocks into one tower, in the order the instruction gives.
kind: task
name: stack_three
env: ../../envs/blocksworld.yaml
format: ../../formats/blocksworld.yaml
feedback: [success, holding]
scene:
  draw:
    blocks: "sample(of_kind('block'), 3, 4)"
slots:
  top: "blocks[0]"
  middle: "blocks[1]"
  bottom: "blocks[2]"
instruction: "stack the {{ top }} on the {{ middle }} and the {{ middle }} on the {{ bottom }}"
goal: "on(top, middle) and on(middle, bottom) and not any o in objects: on(bottom, o)"
max_steps: 20
