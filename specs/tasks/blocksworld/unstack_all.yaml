# Every block on the table, none on another.
kind: task
name: unstack_all
env: ../../envs/blocksworld.yaml
format: ../../formats/blocksworld.yaml
feedback: [success, holding]
scene:
  draw:
    blocks: "sample(of_kind('block'), 4)"
  start:
    - "on(blocks[0], blocks[1])"
    - "on(blocks[2], blocks[3])"
instruction: "put every block on the table"
goal: "held == none and all b in blocks: all c in blocks: not on(b, c)"
max_steps: 20
