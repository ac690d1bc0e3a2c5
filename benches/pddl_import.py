#!/usr/bin/env python3
"""The built-in planner on imported PDDL: benches/planning_compare.py's
problems (the same seed, sizes and instances) written as PDDL, each turned
into specs by `monologue from-pddl` and planned with `monologue plan`
(budget 10 s), one process each.

    cargo build --release --locked
    python3 benches/pddl_import.py [--quick]

Prints one line per problem (solved, plan length, state variables,
heuristic evaluations, grounding + search time) and the totals; needs only
target/release/monologue.
"""

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MONOLOGUE = ROOT / "target" / "release" / "monologue"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="fewer sizes, one instance each")
    args = ap.parse_args()
    if not MONOLOGUE.exists():
        sys.exit("error: no target/release/monologue; run: cargo build --release --locked")
    with tempfile.TemporaryDirectory(prefix="pddl_import.") as tmp:
        tmp = Path(tmp)
        write = [sys.executable, str(ROOT / "benches" / "planning_compare.py"), "--write", str(tmp / "problems")]
        if args.quick:
            write.append("--quick")
        subprocess.run(write, check=True)
        planner = tmp / "planner.yaml"
        planner.write_text("kind: planner\nname: oracle_10s\ntype: oracle\nsearch: {budget_s: 10}\n")

        def order(p):
            parts = p.name.split("-")
            return (parts[0], int(parts[1]), int(parts[2]) if len(parts) > 2 else 0)

        solved = total = 0
        ms_sum = 0.0
        for d in sorted((tmp / "problems").iterdir(), key=order):
            total += 1
            specs = tmp / "specs" / d.name
            r = subprocess.run(
                [str(MONOLOGUE), "-q", "from-pddl", str(d / "domain.pddl"), str(d / "problem.pddl"), "--out", str(specs)],
                capture_output=True, text=True)
            if r.returncode != 0:
                print(f"{d.name}: from-pddl failed: {r.stderr.strip()}")
                continue
            r = subprocess.run(
                [str(MONOLOGUE), "plan", str(specs / "task.yaml"), "--planner", str(planner), "--json"],
                capture_output=True, text=True)
            j = json.loads(r.stdout)
            st = j["stats"]
            ms = st["ground_ms"] + st["search_ms"]
            ms_sum += ms
            ok = bool(j.get("solved"))
            solved += ok
            length = len(j["plan"]) if ok else "-"
            print(f"{d.name:18} {'solved' if ok else 'GAVE UP':8} length {length:>4}  "
                  f"variables {st['variables']:>5}  evaluations {st['evaluations']:>6}  {ms:8.1f} ms")
        print(f"{solved}/{total} solved; grounding + search {ms_sum / 1000:.2f} s in all")


if __name__ == "__main__":
    main()
