# A variant name with a path in it: VARIANT/TASK/seed-N.jsonl would leave --out.
kind: suite
name: suite_variant_name_path
families:
  kitchen: [./support/kitchen_task.yaml]
variants:
  "../../../x": {feedback: [success]}
  "/abs": {}
seeds: 2
