# The sim tabletop prompt of the paper (appendix D, listing 1). One format
# serves the three feedback variants: object only, object + success, object
# + scene; the flow switches parts on with the task's feedback channels.
kind: format
name: tabletop_sim
description: Sim tabletop; Scene/Human/Robot thought/Robot action lines.
prefix: ../../prompts/tabletop_sim.txt
separator: "====="
stop: ["\n"]
invalid:
  retries: 2
kinds:
  objects:
    forms:
      blocks_and_bowls:
        pattern: 'Scene: There is a {blocks:list(", ")} block and a {bowls:list(", ")} bowl.'
        when: blocks != [] and bowls != []
      blocks:
        pattern: 'Scene: There is a {blocks:list(", ")} block.'
        when: bowls == []
      bowls:
        pattern: 'Scene: There is a {bowls:list(", ")} bowl.'
  scene:
    pattern: 'Scene: You have completed [{done:list(", ", "\"")}]'
  instruction:
    pattern: 'Human: {instruction}'
  goal:
    cue: 'Robot thought:'
    pattern: 'Goal state is [{goals:list(", ", "\"")}]'
  thought:
    cue: 'Robot thought:'
    forms:
      none: 'None.'
      free: '{thought}'
  action:
    cue: 'Robot action:'
    blank_before: 1
    forms:
      pick_place: 'Pick{up:""|" up"} the {pick:object} and place it {prep:"on"|"in"} the {place:place}{period:"."|""}'
      done: 'Done{period:"."|""}'
  success:
    pattern: 'Successful action: {ok:bool(True, False)}'
# Sub-goal sentences of the goal list and the scene feedback, tried in order.
relations:
  - {predicate: on, pattern: '{a:object} is on top of {b:object}.'}
  - {predicate: in, pattern: '{a:object} is in the {b:object}.'}
  - {predicate: on, pattern: '{a:object} is on the {b:place}.'}
flow: |
  feedback objects
  say instruction
  if channels.scene {
    plan goal
  }
  repeat at most max_steps {
    plan action
    stop if action.form == "done"
    act
    feedback success
    feedback scene
    if channels.scene {
      plan thought
      stop if thought.form == "none"
    }
  }
  end max_steps
