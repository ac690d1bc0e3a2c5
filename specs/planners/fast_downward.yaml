# The oracle with Fast Downward as its planner (`type: pddl`): at each
# re-plan the model and the current world are written as PDDL to a
# temporary directory and the command below runs there; its plan is
# followed while the world comes out as planned. Needs the planning venv:
#   scripts/process-envs.sh install && eval "$(scripts/process-envs.sh env)"
# (docs/pddl.md).
kind: planner
name: fast_downward
type: pddl
timeout_s: 60
command:
  - "{env:MONOLOGUE_PLANNING_PYTHON}"
  - "{env:MONOLOGUE_FAST_DOWNWARD}"
  - --plan-file
  - "{plan}"
  - --alias
  - lama-first
  - "{domain}"
  - "{problem}"
