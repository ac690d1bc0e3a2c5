#!/usr/bin/env python3
"""TextWorldExpress behind monologue's process protocol (docs/process-env.md).

One JSON request per line on stdin, one JSON answer per line on stdout;
logs go to stderr only. One process serves many episodes: the JVM that
runs the game engine starts at the first reset and is kept, and a game is
loaded again only when `game` or `game_params` change.

reset params:
  game         cookingworld, twc, coin, mapreader, ... (default twc)
  game_params  TextWorldExpress's gameParams string, e.g.
               "numLocations=1,numItemsToPutAway=2,includeDoors=0,limitInventorySize=0"
  fold         train | dev | test (default train)
  step_limit   the episode is done after this many actions (default 50)

Needs the textworld-express package and Java 17+ (scripts/process-envs.sh
installs a venv with it). textworld_express is imported at the first
reset, so `hello` answers at once.
"""

import json
import os
import random
import re
import sys
import time

PROTOCOL = 1
NAME = "textworld_express"
CHANNELS = {"observation": ["message"], "look": ["message"], "inventory": ["message"]}

# What the engine answers to a command it does not parse (1.1.0 says
# "Unknown action: I'm not sure what you mean."); the others are kept for
# other versions.
UNKNOWN_PATTERNS = re.compile(
    r"unknown action|i don't understand|i do not understand|"
    r"not a command that i recognize|i'm not sure what you mean",
    re.IGNORECASE,
)


def log(*parts):
    print("[textworld_express_env]", *parts, file=sys.stderr, flush=True)


def one_line(text):
    """Collapse newlines and runs of whitespace to single spaces."""
    if text is None:
        return ""
    return " ".join(str(text).split())


def norm_action(text):
    return " ".join(str(text).split()).lower()


class Adapter:
    def __init__(self):
        self.env = None
        self.loaded = None  # (game, game_params) currently loaded
        self.step_limit = 50
        self.valid = []  # valid actions of the last answer
        self.gold = []
        self.gold_idx = 0
        self.on_gold = False
        self.moves = 0
        self.loaded_ok = False  # whether the last reset succeeded

    # --- engine -------------------------------------------------------------

    def ensure_env(self):
        if self.env is None:
            t0 = time.monotonic()
            try:
                from textworld_express import TextWorldExpressEnv  # slow: py4j + JVM
            except ImportError as e:
                raise RuntimeError(
                    "textworld_express is not installed for %s (%s): run "
                    "scripts/process-envs.sh install, then "
                    'eval "$(scripts/process-envs.sh env)"' % (sys.executable, e)
                ) from e

            self.env = TextWorldExpressEnv(envStepLimit=self.step_limit)
            log("JVM started in %.2fs" % (time.monotonic() - t0))
        return self.env

    def drop_env(self):
        """Forget the engine after a broken connection; the next reset starts a new one."""
        env, self.env, self.loaded = self.env, None, None
        if env is not None:
            try:
                env.close()
            except Exception:  # noqa: BLE001 - best effort
                pass

    # --- ops ------------------------------------------------------------------

    def hello(self, req):
        return {
            "op": "hello",
            "protocol": PROTOCOL,
            "name": NAME,
            "capabilities": {"valid_actions": True, "expert": True, "seeding": True},
            "channels": CHANNELS,
        }

    def reset(self, req):
        params = req.get("params") or {}
        if not isinstance(params, dict):
            raise ValueError("reset: params must be an object")
        game = str(params.get("game", "twc"))
        game_params = str(params.get("game_params", ""))
        fold = str(params.get("fold", "train"))
        if fold not in ("train", "dev", "test"):
            raise ValueError("reset: fold must be train, dev or test (got %r)" % fold)
        step_limit = params.get("step_limit", 50)
        if isinstance(step_limit, bool) or not isinstance(step_limit, int) or step_limit < 1:
            raise ValueError("reset: step_limit must be a positive integer (got %r)" % (step_limit,))
        seed = req.get("seed")
        if seed is None:
            seed = random.randrange(1000)
            log("reset without seed: using seed", seed)
        if isinstance(seed, bool) or not isinstance(seed, int):
            raise ValueError("reset: seed must be an integer (got %r)" % (seed,))
        if not 0 <= seed < 2**31:
            # The engine takes a Java int; the same seed still maps to the same game.
            log("seed %d is outside 0..2^31-1: using %d" % (seed, seed % 2**31))
            seed %= 2**31

        self.step_limit = step_limit
        self.loaded_ok = False
        try:
            obs, infos, gold = self.start_game(game, game_params, seed, fold)
        except Exception as e:  # noqa: BLE001
            if not is_py4j_error(e):
                raise
            # The JVM went away (crashed, killed): start a new one, once.
            log("engine lost (%s: %s): restarting it" % (type(e).__name__, e))
            self.drop_env()
            obs, infos, gold = self.start_game(game, game_params, seed, fold)

        self.loaded_ok = True
        self.gold, self.gold_idx, self.on_gold = gold, 0, True
        self.moves = 0
        self.valid = sorted(set(infos.get("validActions") or []))
        return {
            "op": "reset",
            "task": one_line(infos.get("taskDescription")),
            "observations": self.observations(obs, infos),
            "valid_actions": self.valid,
            "expert": self.expert(),
            "done": False,
            "success": bool(infos.get("tasksuccess", False)),
            "score": float(infos.get("score", 0.0)),
            "reward": 0.0,
        }

    def start_game(self, game, game_params, seed, fold):
        env = self.ensure_env()
        env.envStepLimit = self.step_limit
        if self.loaded != (game, game_params):
            t0 = time.monotonic()
            self.loaded = None
            env.load(gameName=game, gameParams=game_params)
            self.loaded = (game, game_params)
            log("loaded %s %r in %.2fs" % (game, game_params, time.monotonic() - t0))
        obs, infos = env.reset(seed=seed, gameFold=fold, generateGoldPath=True)
        gold = [str(a) for a in env.getGoldActionSequence()]
        if gold and gold[0].startswith("ERROR"):
            log("no gold path:", gold[0])
            gold = []
        return obs, infos, gold

    def act(self, req):
        if self.env is None or not self.loaded_ok:
            raise ValueError("act before a successful reset")
        text = action_text(req.get("action"))
        if not text.strip():
            raise ValueError("act: empty action")
        # The engine wants the exact action string (case and inner spaces
        # matter), so an action that matches a valid one up to case and
        # whitespace is sent as that valid action.
        by_norm = {norm_action(a): a for a in self.valid}
        command = by_norm.get(norm_action(text), text.strip())
        was_valid = command in self.valid

        obs, reward, done, infos = self.env.step(command)
        self.moves += 1
        answer = one_line(obs)
        understood = not UNKNOWN_PATTERNS.search(answer)
        ok = was_valid and understood

        if self.on_gold and self.gold_idx < len(self.gold) and command == self.gold[self.gold_idx]:
            self.gold_idx += 1
        else:
            self.on_gold = False
        done = bool(done) or self.moves >= self.step_limit
        self.valid = sorted(set(infos.get("validActions") or []))
        return {
            "op": "act",
            "ok": ok,
            "detail": None if ok else answer,
            "observations": self.observations(obs, infos),
            "valid_actions": self.valid,
            "expert": None if done else self.expert(),
            "done": done,
            "success": bool(infos.get("tasksuccess", False)),
            "score": float(infos.get("score", 0.0)),
            "reward": float(reward or 0.0),
        }

    def expert(self):
        # The engine's gold path can hold actions that are not valid when
        # their turn comes (cookingworld with 2+ locations re-opens a
        # container it already opened; the engine answers "Unknown action").
        # Such a step changes nothing, so the expert skips it: what it
        # proposes is always among valid_actions.
        while self.on_gold and self.gold_idx < len(self.gold):
            action = self.gold[self.gold_idx]
            if action in self.valid:
                return action
            log("gold path step %d %r is not a valid action now: skipped" % (self.gold_idx, action))
            self.gold_idx += 1
        return None

    @staticmethod
    def observations(obs, infos):
        return {
            "observation": {"message": one_line(obs)},
            "look": {"message": one_line(infos.get("look"))},
            "inventory": {"message": one_line(infos.get("inventory"))},
        }


def is_py4j_error(e):
    """Whether the connection to the JVM is lost (not: the engine refused a call)."""
    return type(e).__name__ == "Py4JNetworkError"


def action_text(action):
    """The command: action["text"], else the first string among action["args"]."""
    if isinstance(action, str):
        return action
    if not isinstance(action, dict):
        raise ValueError("act: action must be an object")
    text = action.get("text")
    if isinstance(text, str) and text.strip():
        return text
    args = action.get("args")
    if isinstance(args, dict):
        for value in args.values():
            if isinstance(value, str) and value.strip():
                return value
    raise ValueError("act: action has no text")


def main():
    # Keep stdout for protocol lines only: anything else that writes to fd 1
    # (a library, the JVM) goes to stderr.
    out = os.fdopen(os.dup(1), "w", encoding="utf-8")
    os.dup2(2, 1)
    sys.stdout = sys.stderr

    def send(obj):
        out.write(json.dumps(obj, ensure_ascii=False) + "\n")
        out.flush()

    adapter = Adapter()
    ops = {"hello": adapter.hello, "reset": adapter.reset, "act": adapter.act}
    while True:
        line = sys.stdin.readline()
        if not line:
            break  # EOF: same as close
        if not line.strip():
            continue
        try:
            req = json.loads(line)
        except ValueError as e:
            send({"op": "error", "message": "malformed JSON: %s" % e})
            continue
        if not isinstance(req, dict):
            send({"op": "error", "message": "request is not a JSON object"})
            continue
        op = req.get("op")
        if op == "close":
            break
        handler = ops.get(op)
        if handler is None:
            send({"op": "error", "message": "unknown op: %r" % (op,)})
            continue
        try:
            send(handler(req))
        except Exception as e:  # noqa: BLE001 - every failure is an answer
            log("%s failed: %s: %s" % (op, type(e).__name__, e))
            if is_py4j_error(e):
                adapter.drop_env()
            send({"op": "error", "message": "%s: %s" % (type(e).__name__, one_line(e))})
    adapter.drop_env()
    out.close()
    sys.exit(0)


if __name__ == "__main__":
    main()
