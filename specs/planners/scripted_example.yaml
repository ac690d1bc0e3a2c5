# Completions from a list, in order (also `file:` for one completion per line).
kind: planner
name: scripted_example
type: scripted
completions:
  - " find a coke"
  - " pick up the coke"
  - " done."
