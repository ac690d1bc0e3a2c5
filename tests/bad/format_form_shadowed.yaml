# A free-text form before the done form: the planner's "done." would be read
# as a command, so the episode could never stop by its done form.
kind: format
name: shadowed
episode_start: instruction
kinds:
  instruction:
    pattern: 'Human: {instruction:str}'
  action:
    cue: 'Robot {step:int}:'
    forms:
      command: '{command:action}'
      done: 'done.'
flow: |
  say instruction
  repeat at most max_steps {
    plan action
    stop if action.form == "done"
    act
  }
