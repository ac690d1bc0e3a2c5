#!/usr/bin/env bash
# `monologue pddl` on the shipped declared domains, and one episode of the
# built-in oracle against `type: pddl` with Fast Downward (BENCHMARKS.md).
# Needs a release build and the planning venv (scripts/process-envs.sh install).
set -u
cd "$(dirname "$0")/.."
eval "$(scripts/process-envs.sh env)"
M=target/release/monologue
echo "== monologue pddl (mean of 10 runs, wall s)"
for t in specs/tasks/blocksworld/*.yaml specs/tasks/household/*.yaml specs/tasks/kitchen/coke_in_top_drawer.yaml specs/tasks/kitchen/throw_away_soda.yaml specs/tasks/sim/stack_blocks.yaml; do
  s=$(date +%s.%N); for i in $(seq 10); do $M pddl $t --out ${TMPDIR:-/tmp}/monologue-bench-pddl-b >/dev/null || echo FAIL; done; e=$(date +%s.%N)
  n=$(python3 -c "import json;print(len(json.load(open('${TMPDIR:-/tmp}/monologue-bench-pddl-b/actions.json'))))")
  sz=$(cat ${TMPDIR:-/tmp}/monologue-bench-pddl-b/domain.pddl | wc -c)
  echo "$t $(python3 -c "print(f'{($e-$s)/10*1000:.1f} ms')") actions=$n domain_bytes=$sz"
done
echo "== one episode (wall s, mean of 3)"
for t in specs/tasks/blocksworld/reverse_tower.yaml specs/tasks/household/fetch_the_apple.yaml specs/tasks/kitchen/coke_in_top_drawer.yaml; do
  for p in oracle fast_downward; do
    s=$(date +%s.%N); for i in 1 2 3; do $M run $t --planner specs/planners/$p.yaml --seed 0 --out ${TMPDIR:-/tmp}/monologue-bench-pddl-ep.jsonl >/dev/null 2>&1 || echo FAIL; done; e=$(date +%s.%N)
    steps=$(grep -c '"kind":"act"' ${TMPDIR:-/tmp}/monologue-bench-pddl-ep.jsonl)
    echo "$t $p $(python3 -c "print(f'{($e-$s)/3:.3f} s')") acts=$steps"
  done
done
