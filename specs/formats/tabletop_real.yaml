# The real tabletop prompt of the paper (appendix D, listing 2): detector
# feedback as visible and occluded object lists, python-style actions,
# success feedback, STOP.
kind: format
name: tabletop_real
description: Real tabletop; Task/Scene/Robot action/Successful action lines.
prefix: ../../prompts/tabletop_real.txt
separator: "====="
stop: ["\n"]
invalid:
  retries: 2
kinds:
  instruction:
    pattern: 'Task: {instruction}'
    blank_after: 1
  objects:
    pattern: |-
      Scene: Visible objects are [{visible:list(", ", "\"")}]
      Scene: Occluded objects are [{occluded:list(", ", "\"")}]
  action:
    cue: 'Robot action:'
    forms:
      pick_place: 'robot.pick_place("{pick:object}", "{place:place}")'
      stop: 'robot.stop()'
  success:
    pattern: 'Successful action: {ok:bool(True, False)}'
    blank_after: 1
  stopped:
    pattern: 'STOP'
    blank_after: 1
flow: |
  say instruction
  repeat at most max_steps {
    feedback objects
    plan action
    if action.form == "stop" {
      say stopped
      end stop
    }
    act
    feedback success
  }
  end max_steps
