# Household transcripts: numbered actions; after each, whether it worked,
# and after moving or opening something, the room the robot is in (the
# `room` channel) and what it sees there.
kind: format
name: household
description: Household; numbered actions with [success], [room] and [scene] feedback.
prefix: ../../prompts/household.txt
episode_start: instruction
stop: ["\n", "[success:", "[room:", "[scene:"]
invalid:
  retries: 2
kinds:
  instruction:
    pattern: "Human: {instruction}\nRobot: "
    continues: true
  action:
    cue: '{step:int}.'
    forms:
      go_to: 'go to the {location:location}'
      pick_up: 'pick up the {object:object}'
      put_down: 'put down the {object:object}'
      put_in: 'put the {object:object} in the {container:object}'
      open: 'open the {object:object}'
      close: 'close the {object:object}'
      unlock: 'unlock the {door:object}'
      done: 'done.'
  success:
    inline: true
    forms:
      failed:
        pattern: '[success: {ok:bool(yes, no)}]'
        when: not ok
  room:
    inline: true
    pattern: '[room: {name:location}]'
  scene:
    inline: true
    pattern: '[scene: {seen:list(", ")}]'
flow: |
  say instruction
  repeat at most max_steps {
    plan action
    stop if action.form == "done"
    act
    feedback success
    if action.skill in ["go_to", "open"] {
      if channels.room {
        feedback room
      }
      if channels.scene {
        feedback scene
      }
    }
  }
  end max_steps
