"""Parses a PDDL domain and problem with unified-planning and validates a
plan against them (tests/grounded.rs runs it on what `monologue pddl` writes).

    python pddl_validate.py DOMAIN PROBLEM PLAN

PLAN has one ground action a line, `(name)` or `name` (`;` comments are
skipped). Prints the validator's status; exits 0 when the plan is valid,
1 when it is not, 2 when the files do not parse.
"""
import sys

from unified_planning.shortcuts import PlanValidator, get_environment
from unified_planning.io import PDDLReader
from unified_planning.plans import SequentialPlan, ActionInstance


def main():
    domain, problem, plan_path = sys.argv[1:4]
    get_environment().credits_stream = None
    try:
        p = PDDLReader().parse_problem(domain, problem)
    except Exception as e:  # the reader's errors are of many kinds
        print(f"parse error: {e}")
        sys.exit(2)
    steps = []
    with open(plan_path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith(";"):
                continue
            name = line.strip("()").split()[0]
            steps.append(ActionInstance(p.action(name)))
    status = PlanValidator(problem_kind=p.kind).validate(p, SequentialPlan(steps)).status
    print(f"{len(steps)} actions: {status.name}")
    sys.exit(0 if status.name == "VALID" else 1)


main()
