# TextWorldExpress, TWC and CookingWorld, 50 seeds of the train fold, with
# the game's answers as feedback (a scene line from `look around`, then what
# the game says after each command) and without (only the task).
kind: suite
name: textworld
families:
  twc: [../tasks/textworld/twc.yaml]
  cookingworld: [../tasks/textworld/cookingworld.yaml]
variants:
  feedback: {feedback: [look, observation]}
  no_feedback: {feedback: []}
seeds: 50
