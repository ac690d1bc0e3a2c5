# The kitchen prompt with human feedback (appendix D, listing 4): every step
# ends with "and continue" or "and ask: ..."; the human answers on the same
# line and may interject after an action.
kind: format
name: kitchen_human
description: Kitchen with human feedback; and continue / and ask / Human interjections.
prefix: ../../prompts/kitchen_human.txt
prologue: |
  Robot: Hi there, I'm a robot operating in an office kitchen.
  You can ask me to do various tasks and I'll tell you the sequence of actions I would do to accomplish your task.
episode_start: instruction
# The planner writes the action and "and continue" / "and ask: ..."; what
# the human and the env say after it is cut from a completion that goes on.
stop: ["\n", " Human:", "[success:", "[scene:"]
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
  continue:
    inline: true
    pattern: ' and continue'
  ask:
    inline: true
    pattern: ' and ask: {question}'
  answer:
    inline: true
    pattern: ' Human: {answer}'
  interjection:
    inline: true
    pattern: ', Human: {utterance}'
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
    plan action (continue | ask)?
    stop if action.form == "done"
    if ask {
      ask human
    }
    act
    feedback success
    listen human
  }
  end max_steps
