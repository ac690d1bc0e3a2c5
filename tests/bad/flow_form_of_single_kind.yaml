# A kind with a single `pattern:` records no form, so this never holds.
extends: ./support/good_task.yaml
name: flow_form_of_single_kind
flow: |
  say instruction
  repeat at most 3 {
    plan action
    stop if action.form == "done"
    act
    feedback success
    stop if success.form == "default"
  }
  end max_steps
