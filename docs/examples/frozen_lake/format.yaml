kind: format
name: frozen_lake
episode_start: instruction
stop: ["\n", " ("]
kinds:
  instruction:
    pattern: 'Human: {instruction:str}'
  action:
    cue: 'Robot {step:int}:'
    forms:
      done: 'done.'
      command: '{command:action}'
  observation:
    inline: true
    pattern: ' ({message:str})'
flow: |
  say instruction
  repeat at most max_steps {
    plan action
    stop if action.form == "done"
    act
    feedback observation
    end stop if done
  }
  end max_steps
