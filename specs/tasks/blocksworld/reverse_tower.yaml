# A tower of three starts built; the task is to build it upside down.
kind: task
name: reverse_tower
env: ../../envs/blocksworld.yaml
format: ../../formats/blocksworld.yaml
feedback: [success, holding]
scene:
  draw:
    blocks: "sample(of_kind('block'), 3)"
  start:
    - "on(blocks[0], blocks[1])"
    - "on(blocks[1], blocks[2])"
slots:
  top: "blocks[0]"
  bottom: "blocks[2]"
instruction: "turn the tower upside down so that the {{ bottom }} is on top and the {{ top }} at the bottom"
goal: "on(blocks[2], blocks[1]) and on(blocks[1], blocks[0]) and not any o in objects: on(blocks[0], o)"
max_steps: 24
