# Starts no draw can make: two blocks resting on each other (refused at
# once), and a requirement no draw meets (given up after every draw).
kind: task
name: impossible_start
env: ../../specs/envs/blocksworld.yaml
format: ../../specs/formats/blocksworld.yaml
feedback: [success, holding]
scene:
  draw:
    blocks: "sample(of_kind('block'), 2)"
  start:
    - "on(blocks[0], blocks[1])"
    - "on(blocks[1], blocks[0])"
instruction: "put every block on the table"
goal: "all b in blocks: on(b, 'table')"
max_steps: 10
