# Inner-Monologue-style transcripts of text games: the game's task as the
# human's instruction, a scene line from `look around`, then numbered
# commands, each followed by what the game answered (inline feedback).
kind: format
name: textworld
prefix: ../../prompts/textworld_twc.txt
episode_start: instruction
stop: ["\n", " ["]
kinds:
  instruction:
    pattern: 'Human: {instruction:str}'
    blank_before: 1
  look:
    pattern: 'Scene: {message:str}'
  action:
    cue: '{step:int}.'
    forms:
      done: 'done.'
      command: '{command:action}'
  observation:
    inline: true
    pattern: ' [{message:str}]'
flow: |
  say instruction
  feedback look
  repeat at most max_steps {
    plan action
    stop if action.form == "done"
    act
    feedback observation
    end stop if done
  }
  end max_steps
