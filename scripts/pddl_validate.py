"""Parses a PDDL domain and problem with unified-planning and validates a
plan against them (tests/it/grounded.rs runs it on what `monologue pddl` writes).

    python pddl_validate.py DOMAIN PROBLEM PLAN...

Each PLAN has one ground action a line, `(name arg...)` or `name arg...`
(`;` comments are skipped). Prints `PLAN: N actions: STATUS` for each (parsing once);
exits 0 when every plan is valid, 1 when one is not, 2 when the files do
not parse.
"""
import sys

from unified_planning.shortcuts import PlanValidator, get_environment
from unified_planning.io import PDDLReader
from unified_planning.plans import SequentialPlan, ActionInstance


def main():
    domain, problem, plans = sys.argv[1], sys.argv[2], sys.argv[3:]
    get_environment().credits_stream = None
    try:
        p = PDDLReader().parse_problem(domain, problem)
    except Exception as e:  # the reader's errors are of many kinds
        print(f"parse error: {e}")
        sys.exit(2)
    validator = PlanValidator(problem_kind=p.kind)
    ok = True
    for plan_path in plans:
        steps = []
        with open(plan_path) as f:
            for line in f:
                line = line.strip()
                if not line or line.startswith(";"):
                    continue
                name, *args = line.strip("()").split()
                steps.append(ActionInstance(p.action(name), [p.object(a) for a in args]))
        status = validator.validate(p, SequentialPlan(steps)).status
        print(f"{plan_path}: {len(steps)} actions: {status.name}")
        ok = ok and status.name == "VALID"
    sys.exit(0 if ok else 1)


main()
