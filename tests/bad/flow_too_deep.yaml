extends: ./support/good_task.yaml
name: flow_too_deep
flow: |
  say instruction
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  repeat at most 1 {
  plan action
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  }
  end max_steps
