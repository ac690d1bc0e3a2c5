# Two tasks named `good_kitchen` in two families: their transcripts would
# go to the same VARIANT/good_kitchen/seed-N.jsonl files.
kind: suite
name: suite_same_task_name
families:
  fetch: [./support/kitchen_task.yaml]
  grab: [./support/other/kitchen_task.yaml]
seeds: 3
