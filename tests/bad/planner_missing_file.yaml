kind: planner
name: planner_missing_file
type: scripted
file: no_such_script.txt
