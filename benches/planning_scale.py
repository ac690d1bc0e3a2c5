#!/usr/bin/env python3
"""The planning issue's two scale cases, generated into a temporary
directory and run with the release binary under /usr/bin/time: a skill
with five object parameters over 45 objects whose goal is one step away,
and 100 objects with 5,000 start facts (BENCHMARKS.md, "Planning on
declared domains"). Needs `cargo build --release --locked`."""

import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MONOLOGUE = ROOT / "target/release/monologue"

FORMAT = """kind: format
name: {name}
description: Benchmark format.
episode_start: instruction
stop: ["\\n", "[success:"]
kinds:
  instruction:
    pattern: "Human: {{instruction}}\\nRobot: "
    continues: true
  action:
    cue: '{{step:int}}.'
    forms:
{forms}
      done: 'done.'
  success:
    inline: true
    forms:
      failed:
        pattern: '[success: {{ok:bool(yes, no)}}]'
        when: not ok
flow: |
  say instruction
  repeat at most max_steps {{
    plan action
    stop if action.form == "done"
    act
    feedback success
  }}
  end max_steps
"""


def five_params(d: Path, n: int = 45) -> Path:
    objs = "\n".join(f"    p{i}: {{kind: part}}" for i in range(n))
    start = "".join(f"  - \"add fits('p{i}', 'p{i + 1}')\"\n" for i in range(n - 1))
    (d / "env.yaml").write_text(f"""kind: env
name: five_params
description: A skill with five object parameters over {n} parts (benchmark only).
backend: symbolic
vocabulary:
  kinds:
    part: {{}}
  objects:
{objs}
  locations:
    bench: {{tags: [surface]}}
facts:
  fits: {{a: object, b: object}}
  built: {{a: object}}
skills:
  assemble: {{a: object, b: object, c: object, d: object, e: object}}
  done: {{}}
actions:
  assemble:
    pre: "fits(a, b) and fits(b, c) and fits(c, d) and fits(d, e)"
    effects: ["add built(e)"]
start:
{start}""")
    (d / "format.yaml").write_text(FORMAT.format(
        name="five", forms="      assemble: 'assemble {a:object} {b:object} {c:object} {d:object} {e:object}'"))
    placed = "".join(f"    - \"at('p{i}', 'bench')\"\n" for i in range(n))
    (d / "task.yaml").write_text(f"""kind: task
name: five_params
env: env.yaml
format: format.yaml
scene:
  draw:
    parts: "of_kind('part')"
  start:
{placed}instruction: build it
goal: "built('p{n - 1}')"
max_steps: 5
""")
    return d / "task.yaml"


def many_facts(d: Path, n: int = 100, facts: int = 5000) -> Path:
    objs = "\n".join(f"    o{i}: {{kind: thing}}" for i in range(n))
    pairs = [(i, j) for i in range(n) for j in range(n) if i != j][:facts]
    start = "".join(f"  - \"add near('o{i}', 'o{j}')\"\n" for i, j in pairs)
    (d / "env.yaml").write_text(f"""kind: env
name: many_facts
description: {n} objects and {len(pairs)} start facts (benchmark only).
backend: symbolic
vocabulary:
  kinds:
    thing: {{}}
  objects:
{objs}
  locations:
    table: {{tags: [surface]}}
    shelf: {{tags: [surface]}}
facts:
  near: {{a: object, b: object}}
skills:
  pick_up: {{object: object}}
  put_on: {{object: object, place: location}}
  done: {{}}
actions:
  pick_up:
    pre: "held == none"
    effects: ["hold object"]
  put_on:
    pre: "held == object"
    effects: ["put object at place"]
start:
{start}""")
    (d / "format.yaml").write_text(FORMAT.format(
        name="facts",
        forms="      pick_up: 'pick up the {object:object}'\n      put_on: 'put the {object:object} on the {place:location}'"))
    placed = "".join(f"    - \"at('o{i}', 'table')\"\n" for i in range(n))
    (d / "task.yaml").write_text(f"""kind: task
name: many_facts
env: env.yaml
format: format.yaml
scene:
  draw:
    things: "of_kind('thing')"
  start:
{placed}instruction: shelve three
goal: "at('o1', 'shelf') and at('o2', 'shelf') and at('o3', 'shelf')"
max_steps: 20
""")
    return d / "task.yaml"


def timed(args):
    r = subprocess.run(["/usr/bin/time", "-f", "%e %M", *map(str, args)],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"error: {' '.join(map(str, args))} failed:\n{r.stderr}")
    secs, kb = r.stderr.strip().splitlines()[-1].split()
    return float(secs), int(kb) / 1024, r.stdout.strip().splitlines()[-1]


def main():
    if not MONOLOGUE.exists():
        sys.exit("error: no target/release/monologue; run: cargo build --release --locked")
    with tempfile.TemporaryDirectory(prefix="planning_scale.") as tmp:
        for name, make in [("five parameters over 45 objects", five_params),
                           ("100 objects, 5,000 start facts", many_facts)]:
            d = Path(tmp) / make.__name__
            d.mkdir()
            task = make(d)
            s, mb, last = timed([MONOLOGUE, "plan", task])
            print(f"{name}: `plan` {s:.2f} s, {mb:.0f} MB: {last}")
            s, mb, _ = timed([MONOLOGUE, "-q", "run", task, "--planner",
                              ROOT / "specs/planners/oracle.yaml", "--seed", "0",
                              "--out", d / "episode.jsonl"])
            print(f"{name}: oracle episode {s:.2f} s, {mb:.0f} MB")


if __name__ == "__main__":
    main()
