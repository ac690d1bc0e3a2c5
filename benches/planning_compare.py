#!/usr/bin/env python3
"""Side by side: monologue's built-in planner, pyperplan and Fast Downward on
the same generated problems, in one run.

Each problem is generated once (random blocksworld towers, gripper balls) and
written both as PDDL (domain.pddl, problem.pddl) and as a monologue env and
task (a declared `backend: symbolic` env); the two are built from the same
Python description of start and goal. Every plan is validated with
unified-planning against the PDDL: monologue's plan translated action by
action (pick_up/put_on to pick-up, unstack, put-down, stack; the gripper's
actions one for one), which also checks that the monologue task has the
PDDL problem's start and goal. Each planner runs as its own process; CPU
time (user + sys of the child) and maximum RSS come from wait4.

    eval "$(scripts/process-envs.sh env)"
    cargo build --release --locked
    python3 benches/planning_compare.py [--quick] [--out BENCHMARKS-table.md]

needs MONOLOGUE_PLANNING_PYTHON (the venv with pyperplan, up-fast-downward
and unified-planning, made by scripts/process-envs.sh install) and
target/release/monologue. Prints the table (markdown) on stdout.
"""

import argparse
import json
import os
import random
import resource
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MONOLOGUE = ROOT / "target" / "release" / "monologue"
TIMEOUT_S = 60.0

# ---------------------------------------------------------------- problems


def blocksworld(n, rng):
    """Random start and goal towers over n blocks: (start, goal) as lists of
    (block, below) where below is a block or 'table'; the goal lists only
    the blocks on blocks (as IPC's generator does)."""

    def towers():
        blocks = [f"b{i + 1}" for i in range(n)]
        rng.shuffle(blocks)
        on = []
        tops = []
        for b in blocks:
            # Start a new tower or put it on an existing top.
            k = rng.randrange(len(tops) + 1)
            if k == len(tops):
                on.append((b, "table"))
                tops.append(b)
            else:
                on.append((b, tops[k]))
                tops[k] = b
        return on

    start = towers()
    goal = [(b, u) for b, u in towers() if u != "table"]
    return start, goal


BW_DOMAIN = """(define (domain blocksworld)
  (:requirements :strips)
  (:predicates (clear ?x) (ontable ?x) (handempty) (holding ?x) (on ?x ?y))
  (:action pick-up :parameters (?x)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down :parameters (?x)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack :parameters (?x ?y)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack :parameters (?x ?y)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty)) (not (on ?x ?y)))))
"""

BW_ENV = """kind: env
name: blocksworld_bench
description: The shipped blocksworld's model over {n} named blocks (benchmark only).
backend: symbolic
vocabulary:
  kinds:
    block: {{}}
  objects:
{objects}
  locations:
    table: {{tags: [surface]}}
predicates:
  clear:
    params: {{x: object}}
    def: "not any o in objects: on(o, x)"
  directly_on:
    params: {{x: object, y: object}}
    def: "stacked([x, y]) and bottom([x, y]) == y"
    doc: x rests on y with nothing between (on is transitive)
skills:
  pick_up: {{object: object}}
  put_on: {{object: object, place: place}}
  done: {{}}
actions:
  pick_up:
    pre: "held == none and clear(object)"
    effects: ["hold object"]
  put_on:
    pre: "held == object and place != object and (place == 'table' or clear(place))"
    effects: ["put object on place"]
"""


def bw_files(n, start, goal):
    blocks = [f"b{i + 1}" for i in range(n)]
    under = {b: u for b, u in start}
    clear = set(blocks) - {u for u in under.values()}
    init = ["(handempty)"]
    for b, u in start:
        init.append(f"(ontable {b})" if u == "table" else f"(on {b} {u})")
    init += [f"(clear {b})" for b in sorted(clear)]
    problem = (
        f"(define (problem bw{n}) (:domain blocksworld)\n"
        f"  (:objects {' '.join(blocks)})\n"
        f"  (:init {' '.join(init)})\n"
        f"  (:goal (and {' '.join(f'(on {b} {u})' for b, u in goal)})))\n"
    )
    env = BW_ENV.format(
        n=n, objects="\n".join(f"    {b}: {{kind: block}}" for b in blocks)
    )
    task = (
        "kind: task\n"
        f"name: bw{n}\n"
        "env: env.yaml\n"
        f"format: {ROOT / 'specs/formats/blocksworld.yaml'}\n"
        "scene:\n"
        "  draw:\n"
        "    blocks: \"of_kind('block')\"\n"
        "  start:\n"
        + "".join(f"    - \"on('{b}', '{u}')\"\n" for b, u in start)
        + "instruction: build the towers\n"
        f"goal: \"{' and '.join(f'directly_on({b!r}, {u!r})' for b, u in goal)}\"\n"
        "max_steps: 1000\n"
    )
    return BW_DOMAIN, problem, env, task


def bw_to_pddl(plan, start):
    """monologue's pick_up / put_on steps as the 4-operator domain's."""
    under = {b: u for b, u in start}
    out = []
    for step in plan:
        a = step["args"]
        if step["skill"] == "pick_up":
            x = a["object"]
            u = under.pop(x)
            out.append(f"(pick-up {x})" if u == "table" else f"(unstack {x} {u})")
        elif step["skill"] == "put_on":
            x, p = a["object"], a["place"]
            under[x] = p
            out.append(f"(put-down {x})" if p == "table" else f"(stack {x} {p})")
        else:
            raise ValueError(f"unexpected step {step}")
    return out


GR_DOMAIN = """(define (domain gripper-strips)
  (:requirements :strips)
  (:predicates (room ?r) (ball ?b) (gripper ?g) (at-robby ?r) (at ?b ?r) (free ?g) (carry ?o ?g))
  (:action move :parameters (?from ?to)
    :precondition (and (room ?from) (room ?to) (at-robby ?from))
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick :parameters (?obj ?room ?gripper)
    :precondition (and (ball ?obj) (room ?room) (gripper ?gripper) (at ?obj ?room) (at-robby ?room) (free ?gripper))
    :effect (and (carry ?obj ?gripper) (not (at ?obj ?room)) (not (free ?gripper))))
  (:action drop :parameters (?obj ?room ?gripper)
    :precondition (and (ball ?obj) (room ?room) (gripper ?gripper) (carry ?obj ?gripper) (at-robby ?room))
    :effect (and (at ?obj ?room) (free ?gripper) (not (carry ?obj ?gripper)))))
"""

GR_ENV = """kind: env
name: gripper_bench
description: IPC 1998 gripper, {n} balls, two grippers, two rooms (benchmark only).
backend: symbolic
vocabulary:
  kinds:
    ball: {{}}
    gripper: {{categories: [fixed]}}
  objects:
{objects}
    left: {{kind: gripper}}
    right: {{kind: gripper}}
  locations:
    rooma: {{tags: [room]}}
    roomb: {{tags: [room]}}
facts:
  at_ball: {{ball: object, room: location}}
  carry: {{ball: object, gripper: object}}
  free: {{gripper: object}}
skills:
  move: {{to: location}}
  pick: {{ball: object, room: location, gripper: object}}
  drop: {{ball: object, room: location, gripper: object}}
  done: {{}}
actions:
  move:
    pre: "to != robot"
    effects: ["robot at to"]
  pick:
    pre: "kind(ball) == 'ball' and kind(gripper) == 'gripper' and robot == room and at_ball(ball, room) and free(gripper)"
    effects: ["del at_ball(ball, room)", "add carry(ball, gripper)", "del free(gripper)"]
  drop:
    pre: "kind(ball) == 'ball' and kind(gripper) == 'gripper' and robot == room and carry(ball, gripper)"
    effects: ["add at_ball(ball, room)", "del carry(ball, gripper)", "add free(gripper)"]
start:
  - "robot at 'rooma'"
  - "add free('left')"
  - "add free('right')"
"""

GR_FORMAT = """kind: format
name: gripper_bench
description: Numbered gripper actions (benchmark only).
episode_start: instruction
stop: ["\\n"]
kinds:
  instruction:
    pattern: "Human: {instruction}\\nRobot: "
    continues: true
  action:
    cue: '{step:int}.'
    forms:
      move: 'move to {to:location}'
      pick: 'pick {ball:object} in {room:location} with {gripper:object}'
      drop: 'drop {ball:object} in {room:location} from {gripper:object}'
      done: 'done.'
flow: |
  say instruction
  repeat at most max_steps {
    plan action
    stop if action.form == "done"
    act
  }
  end max_steps
"""


def gr_files(n):
    balls = [f"ball{i + 1}" for i in range(n)]
    init = ["(room rooma)", "(room roomb)", "(gripper left)", "(gripper right)"]
    init += [f"(ball {b})" for b in balls]
    init += ["(at-robby rooma)", "(free left)", "(free right)"]
    init += [f"(at {b} rooma)" for b in balls]
    problem = (
        f"(define (problem gripper{n}) (:domain gripper-strips)\n"
        f"  (:objects rooma roomb left right {' '.join(balls)})\n"
        f"  (:init {' '.join(init)})\n"
        f"  (:goal (and {' '.join(f'(at {b} roomb)' for b in balls)})))\n"
    )
    env = GR_ENV.format(
        n=n, objects="\n".join(f"    {b}: {{kind: ball}}" for b in balls)
    )
    task = (
        "kind: task\n"
        f"name: gripper{n}\n"
        "env: env.yaml\n"
        "format: format.yaml\n"
        "scene:\n"
        "  draw:\n"
        "    balls: \"of_kind('ball')\"\n"
        "    grippers: \"of_kind('gripper')\"\n"
        "  start:\n"
        + "".join(f"    - \"at_ball('{b}', 'rooma')\"\n" for b in balls)
        + "instruction: move the balls to room b\n"
        f"goal: \"{' and '.join(f'at_ball({b!r}, {chr(39)}roomb{chr(39)})' for b in balls)}\"\n"
        "max_steps: 1000\n"
    )
    return GR_DOMAIN, problem, env, task


def gr_to_pddl(plan, _start):
    room = "rooma"
    out = []
    for step in plan:
        a = step["args"]
        if step["skill"] == "move":
            out.append(f"(move {room} {a['to']})")
            room = a["to"]
        else:
            out.append(f"({step['skill']} {a['ball']} {a['room']} {a['gripper']})")
    return out


# ---------------------------------------------------------------- running


def measured(cmd, cwd, env=None):
    """Runs cmd under /usr/bin/time, its process group killed after the
    timeout; (returncode or None on timeout, stdout, CPU seconds (user +
    system, children included), max RSS in MB)."""
    p = subprocess.Popen(
        ["/usr/bin/time", "-f", "MONOLOGUE_BENCH %U %S %M"] + cmd,
        cwd=cwd,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        env=env,
        start_new_session=True,
    )
    try:
        out, err = p.communicate(timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, 9)
        p.communicate()
        return None, "", TIMEOUT_S, None
    for line in err.decode(errors="replace").splitlines()[::-1]:
        if line.startswith("MONOLOGUE_BENCH "):
            _, u, sy, m = line.split()
            return p.returncode, out.decode(errors="replace"), float(u) + float(sy), int(m) / 1024.0
    raise RuntimeError(f"{cmd[0]}: no usage line: {err[-2000:]!r}")


def parse_plan_file(path):
    steps = []
    for line in Path(path).read_text().splitlines():
        line = line.strip()
        if line.startswith("(") and not line.startswith(";"):
            steps.append(line.lower())
    return steps


VALIDATE = r"""
import sys, json
from unified_planning.shortcuts import get_environment, PlanValidator
from unified_planning.io import PDDLReader
from unified_planning.plans import SequentialPlan, ActionInstance
get_environment().credits_stream = None
domain, problem, plans = sys.argv[1], sys.argv[2], json.loads(sys.stdin.read())
p = PDDLReader().parse_problem(domain, problem)
out = []
for steps in plans:
    acts = []
    for s in steps:
        name, *args = s.strip("()").split()
        a = p.action(name)
        acts.append(ActionInstance(a, [p.object(x) for x in args]))
    plan = SequentialPlan(acts)
    r = PlanValidator(problem_kind=p.kind).validate(p, plan)
    out.append(str(r.status.name))
print(json.dumps(out))
"""


def validate(py, domain, problem, plans):
    p = subprocess.run(
        [py, "-c", VALIDATE, str(domain), str(problem)],
        input=json.dumps(plans),
        capture_output=True,
        text=True,
        timeout=600,
    )
    if p.returncode != 0:
        raise RuntimeError(f"validation failed to run: {p.stderr[-2000:]}")
    return json.loads(p.stdout)


def solve_all(py, fd, d, to_pddl, start):
    """Runs the three planners on directory d; a dict per planner."""
    res = {}
    env = dict(os.environ, PYTHONHASHSEED="0")
    # monologue
    cmd = [str(MONOLOGUE), "plan", "task.yaml", "--json"]
    rc, out, cpu, rss = measured(cmd, d)
    r = {"cpu": cpu, "rss": rss, "solved": False, "length": None, "plan": None, "search": None}
    if rc == 0:
        j = json.loads(out)
        r["plan"] = to_pddl(j["plan"], start)
        r["length"] = len(r["plan"])
        r["solved"] = True
        r["search"] = (j["stats"].get("ground_ms", 0) + j["stats"].get("search_ms", 0)) / 1000.0
    elif rc is not None and rc != 1:
        raise RuntimeError(f"monologue plan failed in {d}: {out[-2000:]}")
    res["monologue"] = r
    # pyperplan
    cmd = [str(Path(py).parent / "pyperplan"), "-s", "gbf", "-H", "hff", "domain.pddl", "problem.pddl"]
    soln = d / "problem.pddl.soln"
    if soln.exists():
        soln.unlink()
    rc, out, cpu, rss = measured(cmd, d, env)
    r = {"cpu": cpu, "rss": rss, "solved": False, "length": None, "plan": None, "search": None}
    if rc == 0 and soln.exists():
        r["plan"] = parse_plan_file(soln)
        r["length"] = len(r["plan"])
        r["solved"] = True
    res["pyperplan"] = r
    # Fast Downward
    plan_file = d / "sas_plan"
    if plan_file.exists():
        plan_file.unlink()
    cmd = [py, fd, "--plan-file", "sas_plan", "--alias", "lama-first", "domain.pddl", "problem.pddl"]
    rc, out, cpu, rss = measured(cmd, d)
    r = {"cpu": cpu, "rss": rss, "solved": False, "length": None, "plan": None, "search": None}
    if rc == 0 and plan_file.exists():
        r["plan"] = parse_plan_file(plan_file)
        r["length"] = len(r["plan"])
        r["solved"] = True
        for line in out.splitlines():
            if "Search time:" in line:
                r["search"] = float(line.split("Search time:")[1].strip().rstrip("s"))
    res["fd"] = r
    names = [k for k in res if res[k]["solved"]]
    status = validate(py, d / "domain.pddl", d / "problem.pddl", [res[k]["plan"] for k in names])
    for k, s in zip(names, status):
        res[k]["valid"] = s == "VALID"
        if s != "VALID":
            raise RuntimeError(f"{k}'s plan in {d} is {s}")
    return res


def write_only(out, args):
    """The same problems as a run with these arguments, written to `out`:
    `blocksworld-N-I/` and `gripper-N/`, each with domain.pddl, problem.pddl,
    env.yaml and task.yaml (and format.yaml for gripper)."""
    rng = random.Random(args.seed)
    bw_sizes = [4, 8, 12, 16, 20, 25, 30] if not args.quick else [4, 8]
    gr_sizes = [4, 8, 12, 20, 30, 40] if not args.quick else [4, 8]
    instances = 1 if args.quick else 5
    for n in bw_sizes:
        for i in range(instances):
            start, goal = blocksworld(n, rng)
            write_case(out / f"blocksworld-{n}-{i}", bw_files(n, start, goal), False)
    for n in gr_sizes:
        write_case(out / f"gripper-{n}", gr_files(n), True)


def write_case(d, files, own_format):
    d.mkdir(parents=True, exist_ok=True)
    domain, problem, env, task = files
    (d / "domain.pddl").write_text(domain)
    (d / "problem.pddl").write_text(problem)
    (d / "env.yaml").write_text(env)
    (d / "task.yaml").write_text(task)
    if own_format:
        (d / "format.yaml").write_text(GR_FORMAT)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="fewer sizes, one instance each")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--timeout", type=float, default=60.0, help="seconds per planner run (default 60)")
    ap.add_argument("--write", metavar="DIR", help="only write the generated problems to DIR (one directory each) and stop")
    args = ap.parse_args()
    global TIMEOUT_S
    TIMEOUT_S = args.timeout
    if args.write:
        return write_only(Path(args.write), args)
    py = os.environ.get("MONOLOGUE_PLANNING_PYTHON")
    if not py:
        sys.exit('error: MONOLOGUE_PLANNING_PYTHON is not set; run: eval "$(scripts/process-envs.sh env)"')
    fd = os.environ.get("MONOLOGUE_FAST_DOWNWARD")
    if not fd:
        sys.exit('error: MONOLOGUE_FAST_DOWNWARD is not set; run: eval "$(scripts/process-envs.sh env)"')
    if not MONOLOGUE.exists():
        sys.exit("error: no target/release/monologue; run: cargo build --release --locked")
    rng = random.Random(args.seed)
    bw_sizes = [4, 8, 12, 16, 20, 25, 30] if not args.quick else [4, 8]
    gr_sizes = [4, 8, 12, 20, 30, 40] if not args.quick else [4, 8]
    instances = 1 if args.quick else 5
    cases = []
    for n in bw_sizes:
        for i in range(instances):
            start, goal = blocksworld(n, rng)
            cases.append((f"blocksworld {n}", bw_files(n, start, goal), bw_to_pddl, start, False))
    for n in gr_sizes:
        cases.append((f"gripper {n}", gr_files(n), gr_to_pddl, None, True))
    rows = {}
    order = []
    with tempfile.TemporaryDirectory(prefix="planning_compare.") as tmp:
        for k, (name, files, to_pddl, start, own_format) in enumerate(cases):
            d = Path(tmp) / f"p{k:03d}"
            write_case(d, files, own_format)
            res = solve_all(py, fd, d, to_pddl, start)
            print(f"{name}: " + ", ".join(
                f"{p} {'%.2fs %s' % (r['cpu'], r['length']) if r['solved'] else 'unsolved'}"
                for p, r in res.items()), file=sys.stderr)
            if name not in rows:
                rows[name] = []
                order.append(name)
            rows[name].append(res)
    print(table(order, rows, instances))


def table(order, rows, instances):
    def cell(rs, p):
        solved = [r[p] for r in rs if r[p]["solved"]]
        n = len(rs)
        if not solved:
            return f"0/{n} solved"
        cpu = max(r["cpu"] for r in solved)
        ln = sum(r["length"] for r in solved) / len(solved)
        rss = max((r["rss"] or 0) for r in solved)
        s = f"{len(solved)}/{n}; {cpu:.2f} s, {ln:.1f} steps, {rss:.0f} MB"
        searches = [r["search"] for r in solved if r["search"] is not None]
        if searches:
            s += f" (search {max(searches) * 1000:.1f} ms)"
        return s

    out = [
        "| problem (instances) | monologue plan | pyperplan 2.1 (GBFS, hFF) | Fast Downward lama-first |",
        "|---|---|---|---|",
    ]
    tot = {"monologue": 0.0, "fd": 0.0}
    ratio = []
    for name in order:
        rs = rows[name]
        out.append(f"| {name} ({len(rs)}) | {cell(rs, 'monologue')} | {cell(rs, 'pyperplan')} | {cell(rs, 'fd')} |")
        for r in rs:
            for p in tot:
                if r[p]["solved"] and r[p]["search"] is not None:
                    tot[p] += r[p]["search"]
            lens = [r[p]["length"] for p in ("monologue", "pyperplan", "fd") if r[p]["solved"]]
            if r["monologue"]["solved"]:
                ratio.append(r["monologue"]["length"] / min(lens))
    out.append("")
    out.append(
        f"Cells: solved within {TIMEOUT_S:.0f} s; the slowest instance's CPU time (whole process); "
        "mean plan length (PDDL actions); the largest max RSS; in brackets the slowest search "
        "(monologue: grounding + search; Fast Downward: its `Search time`). "
        f"Total search time: monologue {tot['monologue'] * 1000:.0f} ms, Fast Downward {tot['fd'] * 1000:.0f} ms; "
        f"monologue's plan length over the shortest of the three: at most {max(ratio):.2f}, mean {sum(ratio) / len(ratio):.2f}."
    )
    return "\n".join(out)


if __name__ == "__main__":
    main()
