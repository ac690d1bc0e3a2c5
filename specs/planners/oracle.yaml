# The default planner: reads the world state and the goal and writes the
# next correct line in the task's format. Runs offline.
kind: planner
name: oracle
type: oracle
