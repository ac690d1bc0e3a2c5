# Blocksworld transcripts: the human's instruction, then numbered actions;
# after each, whether it worked and what the gripper holds (the `holding`
# channel, which the kitchen and the tabletop do not have).
kind: format
name: blocksworld
description: Blocksworld; numbered actions with [success] and [holding] feedback.
prefix: ../../prompts/blocksworld.txt
episode_start: instruction
stop: ["\n", "[success:", "[holding:"]
invalid:
  retries: 2
kinds:
  instruction:
    pattern: "Human: {instruction}\nRobot: "
    continues: true
    blank_before: 1
  action:
    cue: '{step:int}.'
    forms:
      pick_up: 'pick up the {object:object}'
      put_on: 'put the {object:object} on the {place:place}'
      done: 'done.'
  success:
    inline: true
    forms:
      failed:
        pattern: '[success: {ok:bool(yes, no)}]'
        when: not ok
  holding:
    inline: true
    forms:
      nothing:
        pattern: '[holding: nothing]'
        when: object == none
      something:
        pattern: '[holding: {object:object}]'
        when: object != none
flow: |
  say instruction
  repeat at most max_steps {
    plan action
    stop if action.form == "done"
    act
    feedback success
    if channels.holding {
      feedback holding
    }
  }
  end max_steps
