# The kitchen prompt of the paper (appendix D, listing 3): numbered steps
# after a greeting, with inline success and scene feedback.
kind: format
name: kitchen
description: Kitchen mobile manipulation; numbered steps with [success] and [scene] feedback.
prefix: ../../prompts/kitchen.txt
prologue: |
  Robot: Hi there, I'm a robot operating in an office kitchen.
  You can ask me to do various tasks and I'll tell you the sequence of actions I would do to accomplish your task.
episode_start: instruction
# The planner writes the action; the feedback after it on the same line is
# the env's, so a model that goes on to write "[success: ..." is cut there.
stop: ["\n", "[success:", "[scene:"]
invalid:
  retries: 2
kinds:
  instruction:
    pattern: "Human: {instruction}\nRobot: "
    continues: true
  action:
    cue: '{step:int}.'
    forms:
      find: 'find {det:"a "|"an "|"the "|""}{object:object}'
      pick_up: 'pick up {det:"the "|"a "|"an "|""}{object:object}'
      go_to: 'go to {det:"the "|""}{location:location}'
      put_down: 'put down {det:"the "|"a "|"an "|""}{object:object}'
      bring: 'bring it to you'
      open: 'open the {drawer:drawer}'
      close: 'close the {drawer:drawer}'
      done: 'done{period:"."|""}'
  success:
    inline: true
    forms:
      failed:
        pattern: '[success: {ok:bool(yes, no)}]'
        when: not ok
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
    if channels.scene {
      if action.skill in ["find", "pick_up", "put_down"] {
        feedback scene
      }
    }
  }
  end max_steps
