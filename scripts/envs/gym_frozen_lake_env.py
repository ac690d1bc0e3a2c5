#!/usr/bin/env python3
"""gymnasium's FrozenLake-v1 as a text env for monologue (docs/process-env.md).

The example of what a user writes for their own simulator: read one JSON
request per line on stdin, answer one JSON line on stdout (flush), log to
stderr. reset params: is_slippery (default false), map_name ("4x4").
Actions are "move left/down/right/up"; expert is the next move of a
shortest path to the goal that avoids holes (None if there is none).
"""
import json, sys
from collections import deque
import gymnasium as gym

MOVES = ["move left", "move down", "move right", "move up"]  # gym actions 0..3
DELTA = [(0, -1), (1, 0), (0, 1), (-1, 0)]
TILES = {"S": "the start, frozen ice", "F": "frozen ice", "H": "a hole", "G": "the goal"}
env = desc = None
state = 0

def expert():  # BFS from the goal backwards gives each cell its next move
    n, m = len(desc), len(desc[0])
    goal = next((r, c) for r in range(n) for c in range(m) if desc[r][c] == "G")
    nxt, queue = {goal: None}, deque([goal])
    while queue:
        r, c = queue.popleft()
        for a, (dr, dc) in enumerate(DELTA):  # the cell (r-dr, c-dc) reaches (r, c) by move a
            p = (r - dr, c - dc)
            if 0 <= p[0] < n and 0 <= p[1] < m and p not in nxt and desc[p[0]][p[1]] != "H":
                nxt[p] = MOVES[a]
                queue.append(p)
    return nxt.get(divmod(state, m))

def answer(op, done=False, success=False, reward=0.0, **extra):
    r, c = divmod(state, len(desc[0]))
    gr, gc = next((i, row.index("G")) for i, row in enumerate(desc) if "G" in row)
    obs = f"You are at row {r}, column {c}, on {TILES[desc[r][c]]}. The goal is at row {gr}, column {gc}."
    return {"op": op, "observations": {"observation": {"message": obs}}, "valid_actions": sorted(MOVES),
            "expert": None if done else expert(), "done": done, "success": success,
            "score": 1.0 if success else 0.0, "reward": reward, **extra}

def handle(req):
    global env, desc, state
    if req.get("op") == "hello":
        return {"op": "hello", "protocol": 1, "name": "gym_frozen_lake",
                "capabilities": {"valid_actions": True, "expert": True, "seeding": True},
                "channels": {"observation": ["message"]}}
    if req.get("op") == "reset":
        p = req.get("params") or {}
        env = gym.make("FrozenLake-v1", is_slippery=bool(p.get("is_slippery", False)),
                       map_name=p.get("map_name", "4x4"))
        state, _ = env.reset(seed=req.get("seed"))
        desc = [bytes(row).decode() for row in env.unwrapped.desc]
        return answer("reset", task="Walk over the frozen lake to the goal without falling into a hole.")
    if req.get("op") == "act":
        text = " ".join(str((req.get("action") or {}).get("text", "")).lower().split())
        if text not in MOVES:
            return answer("act", ok=False, detail=f"unknown action {text!r}; say one of {MOVES}")
        state, reward, terminated, truncated, _ = env.step(MOVES.index(text))
        success = desc[state // len(desc[0])][state % len(desc[0])] == "G"
        return answer("act", terminated or truncated, success, float(reward), ok=True, detail=None)
    return {"op": "error", "message": f"unknown op {req.get('op')!r}"}

for line in sys.stdin:
    try:
        req = json.loads(line)
        if req.get("op") == "close":
            break
        reply = handle(req)
    except Exception as e:  # a bad request or a simulator error is an answer, not a crash
        reply = {"op": "error", "message": f"{type(e).__name__}: {e}"}
    print(json.dumps(reply), flush=True)
