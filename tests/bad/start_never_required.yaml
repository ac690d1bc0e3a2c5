# A requirement no draw of two blocks meets.
kind: task
name: never_required
env: ../../specs/envs/blocksworld.yaml
format: ../../specs/formats/blocksworld.yaml
feedback: [success, holding]
scene:
  draw:
    blocks: "sample(of_kind('block'), 2)"
  require: "blocks[0] == blocks[1]"
instruction: "put every block on the table"
goal: "all b in blocks: on(b, 'table')"
max_steps: 10
