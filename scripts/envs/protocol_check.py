#!/usr/bin/env python3
"""Self-test of an adapter for monologue's process protocol (docs/process-env.md).

    protocol_check.py PYTHON ADAPTER [--game twc --game-params "..."] [--fold train]
                      [--seeds 0..49] [--param KEY=VALUE ...] [--bad-param KEY=VALUE ...]
                      [--expert-runs 2] [--processes 1] [--timeout 30] [--direct]
    protocol_check.py PYTHON ADAPTER --self-test [--seeds 0..4] [--expert-runs 3]

Starts `PYTHON ADAPTER` as a subprocess and speaks the protocol to it: hello,
a malformed line and an unknown op (both must be answered with op "error"),
resets with bad params (each must be answered with op "error"), then for
each seed a reset and the expert's actions until done, then the first seed
again (with seeding, the same seed must give the same start), then close
(the program must exit within a second). Every answer is checked: one JSON
object per line, the right op, the fields the protocol names with the right
types, every channel hello declared (each text in it one line, not empty),
the expert's action among the valid actions. Prints one summary line per game (expert success rate, mean steps,
seconds per act) and exits 1 on any protocol violation.

The expert must be reproducible: each seed is played --expert-runs times
(default 2) and must give the same expert actions and the same end every
time. --processes 2 plays the seeds once more in a fresh process (in reverse
order), whose experts must match the first process's.

The bad params are --bad-param overrides of the reset params (e.g.
--bad-param game_params=numLocations=abc), and for textworld_express with
--game a built-in list (bad_params: an unknown game or key, a value that is
not an integer, a negative and a huge one).

--self-test runs all of it for every game a known adapter serves (SELF_TESTS:
textworld_express's eight games, some with more than one set of params, and
gym_frozen_lake): the bad params, then each seed (default 0..4) played
--expert-runs times (default 3) in one process and once in a second one.
It prints, per game and seed, the expert's steps, whether its actions were
identical over all runs and whether it succeeded, and exits 1 unless all
were identical and successful.

--direct also plays the same expert episodes calling textworld_express in a
process of its own (PYTHON, no protocol) and prints the mean seconds per
step of both: the per-step overhead of the protocol. It needs --game. It
plays the engine's gold path, which for coin and twc is not the adapter's
expert (a random walk the adapter replaces): compare per-step times only.

Exit codes: 0 fine, 1 protocol violation (or --min-success not reached),
2 usage error or the adapter could not be started.
"""

import argparse
import collections
import json
import os
import queue
import subprocess
import sys
import threading
import time


class Violation(Exception):
    pass


def parse_seeds(spec):
    seeds = []
    for part in spec.split(","):
        part = part.strip()
        if not part:
            continue
        if ".." in part:
            lo, hi = part.split("..", 1)
            seeds.extend(range(int(lo), int(hi) + 1))
        else:
            seeds.append(int(part))
    if not seeds:
        raise argparse.ArgumentTypeError("no seeds in %r" % spec)
    return seeds


def parse_param(text):
    if "=" not in text:
        raise argparse.ArgumentTypeError("--param wants KEY=VALUE, got %r" % text)
    key, value = text.split("=", 1)
    try:
        value = json.loads(value)
    except ValueError:
        pass  # a plain string
    return key, value


# --- the adapter process ------------------------------------------------------


class Adapter:
    def __init__(self, argv, timeout, verbose):
        self.timeout = timeout
        self.stderr_tail = collections.deque(maxlen=40)
        self.lines = queue.Queue()
        self.proc = subprocess.Popen(
            argv, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
            text=True, encoding="utf-8", bufsize=1,
        )
        threading.Thread(target=self._read_stdout, daemon=True).start()
        threading.Thread(target=self._read_stderr, args=(verbose,), daemon=True).start()

    def _read_stdout(self):
        for line in self.proc.stdout:
            self.lines.put(line)
        self.lines.put(None)

    def _read_stderr(self, verbose):
        for line in self.proc.stderr:
            self.stderr_tail.append(line.rstrip("\n"))
            if verbose:
                sys.stderr.write("  | " + line)

    def send_raw(self, text):
        try:
            self.proc.stdin.write(text + "\n")
            self.proc.stdin.flush()
        except (BrokenPipeError, OSError) as e:
            raise Violation("the adapter closed its stdin (%s)" % e)

    def request(self, obj, timeout=None):
        self.send_raw(json.dumps(obj))
        return self.receive(obj.get("op"), timeout)

    def receive(self, what, timeout=None):
        try:
            line = self.lines.get(timeout=timeout or self.timeout)
        except queue.Empty:
            raise Violation("no answer to %s within %ss" % (what, timeout or self.timeout))
        if line is None:
            raise Violation("the adapter exited (code %s) instead of answering %s"
                            % (self.proc.poll(), what))
        try:
            answer = json.loads(line)
        except ValueError:
            raise Violation("answer to %s is not JSON: %r" % (what, line[:200]))
        if not isinstance(answer, dict):
            raise Violation("answer to %s is not a JSON object: %r" % (what, line[:200]))
        return answer

    def close(self):
        """Send close; return seconds until exit, or None if it had to be killed."""
        t0 = time.perf_counter()
        try:
            self.send_raw(json.dumps({"op": "close"}))
            self.proc.stdin.close()
        except (Violation, OSError):
            pass
        try:
            self.proc.wait(timeout=1.0)
            return time.perf_counter() - t0
        except subprocess.TimeoutExpired:
            self.kill()
            return None

    def kill(self):
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()


# --- answer checks --------------------------------------------------------------


def need(answer, key, types, what, nullable=False):
    if key not in answer:
        raise Violation("%s answer lacks %r: %s" % (what, key, short(answer)))
    value = answer[key]
    if value is None and nullable:
        return value
    if isinstance(value, bool) and bool not in types:
        raise Violation("%s answer: %r is a bool: %s" % (what, key, short(answer)))
    if not isinstance(value, types):
        raise Violation("%s answer: %r has the wrong type (%s): %s"
                        % (what, key, type(value).__name__, short(answer)))
    return value


def short(obj):
    text = json.dumps(obj)
    return text if len(text) < 300 else text[:300] + "..."


def check_op(answer, op):
    if answer.get("op") == "error":
        raise Violation("%s answered op error: %s" % (op, answer.get("message")))
    if answer.get("op") != op:
        raise Violation("%s answered op %r: %s" % (op, answer.get("op"), short(answer)))


def check_hello(answer):
    check_op(answer, "hello")
    if answer.get("protocol") != 1:
        raise Violation("hello: protocol is %r, not 1" % answer.get("protocol"))
    need(answer, "name", (str,), "hello")
    caps = need(answer, "capabilities", (dict,), "hello")
    for cap in ("valid_actions", "expert", "seeding"):
        if cap in caps and not isinstance(caps[cap], bool):
            raise Violation("hello: capability %r is not a bool" % cap)
    channels = need(answer, "channels", (dict,), "hello")
    for name, fields in channels.items():
        if not isinstance(fields, list) or not all(isinstance(f, str) for f in fields):
            raise Violation("hello: channel %r fields are not a list of strings" % name)
    return caps, channels


def check_step(answer, op, caps, channels):
    check_op(answer, op)
    obs = need(answer, "observations", (dict,), op)
    for name, fields in channels.items():
        if not isinstance(obs.get(name), dict):
            raise Violation("%s: observations lack channel %r: %s" % (op, name, short(answer)))
        for field in fields:
            if field not in obs[name]:
                raise Violation("%s: channel %r lacks field %r" % (op, name, field))
            if field == "message" and not isinstance(obs[name][field], str):
                raise Violation("%s: %s.text is not a string" % (op, name))
        for field, value in obs[name].items():
            # A text becomes part of a transcript line that must read back.
            if isinstance(value, str) and not value:
                raise Violation("%s: channel %r field %r is empty: a text must hold some text "
                                "(for nothing, words that say so)" % (op, name, field))
            if isinstance(value, str) and ("\n" in value or "\r" in value):
                raise Violation("%s: channel %r field %r holds a line break: a text is one line"
                                % (op, name, field))
    for key in ("done", "success"):
        need(answer, key, (bool,), op)
    for key in ("score", "reward"):
        need(answer, key, (int, float), op)
    valid = None
    if caps.get("valid_actions"):
        valid = need(answer, "valid_actions", (list,), op)
        if not all(isinstance(a, str) for a in valid):
            raise Violation("%s: valid_actions holds a non-string" % op)
    expert = None
    if caps.get("expert"):
        expert = need(answer, "expert", (str,), op, nullable=True)
        if expert is not None and valid is not None and expert not in valid:
            raise Violation("%s: expert %r is not among valid_actions %r" % (op, expert, valid))
    if op == "reset":
        need(answer, "task", (str,), op)
    if op == "act":
        need(answer, "ok", (bool,), op)
        need(answer, "detail", (str,), op, nullable=True)
    return expert


# --- playing ------------------------------------------------------------------------

# One expert episode: its seed, the expert's actions and how it ended.
Episode = collections.namedtuple(
    "Episode", "seed actions done success score stuck not_ok reset_s act_s")


def trace(ep):
    """What must be the same every time a seed is played: the actions and the end."""
    return ep.actions, ep.done, ep.success, ep.score


def difference(ep, other):
    """Where two episodes of a seed part, in words."""
    for i, (a, b) in enumerate(zip(ep.actions, other.actions)):
        if a != b:
            return "expert step %d is %r, there %r" % (i + 1, a, b)
    if len(ep.actions) != len(other.actions):
        return "%d expert steps, there %d" % (len(ep.actions), len(other.actions))
    return "the same actions end with done=%s success=%s score=%s, there %s %s %s" % (
        ep.done, ep.success, ep.score, other.done, other.success, other.score)


def open_adapter(args):
    """Start the adapter and check hello and its answers to a malformed line
    and an unknown op: (adapter, capabilities, channels, name, hello seconds).
    """
    t0 = time.perf_counter()
    try:
        adapter = Adapter([args.python, args.adapter], args.timeout, args.verbose)
    except OSError as e:
        print("cannot start %s %s: %s" % (args.python, args.adapter, e), file=sys.stderr)
        sys.exit(2)
    try:
        hello = adapter.request({"op": "hello", "protocol": 1, "monologue": "protocol_check"})
        hello_s = time.perf_counter() - t0
        caps, channels = check_hello(hello)
        if not caps.get("expert"):
            raise Violation("hello: the adapter has no expert; nothing to play")

        # Robustness: a bad line and an unknown op are answered, and it goes on.
        adapter.send_raw("this is not json")
        bad = adapter.receive("a malformed line")
        if bad.get("op") != "error" or not isinstance(bad.get("message"), str):
            raise Violation("malformed line not answered with op error: %s" % short(bad))
        bad = adapter.request({"op": "no_such_op"})
        if bad.get("op") != "error" or not isinstance(bad.get("message"), str):
            raise Violation("unknown op not answered with op error: %s" % short(bad))
    except Violation as e:
        fail(adapter, e)
    return adapter, caps, channels, hello["name"], hello_s


def close_adapter(adapter):
    """Send close: the adapter must exit with code 0 within a second. Returns the seconds."""
    close_s = adapter.close()
    if close_s is None:
        raise Violation("the adapter did not exit within 1 s of close")
    if adapter.proc.returncode != 0:
        raise Violation("the adapter exited with code %s after close" % adapter.proc.returncode)
    return close_s


def fail(adapter, e):
    """Report a protocol violation with the adapter's last stderr lines; exit 1."""
    adapter.kill()
    print("PROTOCOL VIOLATION: %s" % e)
    if adapter.stderr_tail:
        print("adapter stderr (last lines):")
        for line in adapter.stderr_tail:
            print("  | " + line)
    sys.exit(1)


def play_episode(adapter, seed, params, caps, channels, max_steps):
    """Reset with `seed`, play the expert until done: (the reset answer, Episode)."""
    t = time.perf_counter()
    answer = adapter.request({"op": "reset", "seed": seed, "params": params})
    reset_s = time.perf_counter() - t
    expert = check_step(answer, "reset", caps, channels)
    first = answer
    actions, act_s, stuck, not_ok = [], [], False, 0
    while not answer["done"] and len(actions) < max_steps:
        if expert is None:
            stuck = True
            break
        t = time.perf_counter()
        answer = adapter.request({"op": "act", "action": {
            "skill": "command", "args": {"command": expert}, "text": expert}})
        act_s.append(time.perf_counter() - t)
        actions.append(expert)
        expert = check_step(answer, "act", caps, channels)
        if not answer["ok"]:
            not_ok += 1
    return first, Episode(seed, tuple(actions), answer["done"], answer["success"],
                          float(answer["score"]), stuck, not_ok, reset_s, act_s)


def check_same(first, ep, reference=None):
    """The expert is reproducible: an episode of a seed must be the same as
    the first one of that seed (kept in `first`), and as the one of a first
    process (`reference`, by seed).
    """
    earlier = first.setdefault(ep.seed, ep)
    for other, where in ((earlier, "an earlier run"),
                         ((reference or {}).get(ep.seed), "the first process")):
        if other is not None and trace(other) != trace(ep):
            raise Violation("the expert is not reproducible: seed %s played again: %s (%s)"
                            % (ep.seed, difference(ep, other), where))


def check_bad_params(adapter, seed, params, overrides):
    """Each reset with params changed by one of `overrides` must be answered
    with op error. Returns [(override, message)].
    """
    refused = []
    for override in overrides:
        answer = adapter.request({"op": "reset", "seed": seed, "params": dict(params, **override)})
        if answer.get("op") != "error" or not isinstance(answer.get("message"), str):
            raise Violation("reset with bad params %s not answered with op error: %s"
                            % (json.dumps(override), short(answer)))
        refused.append((override, answer["message"]))
    return refused


# Resets textworld_express must refuse, by game: overrides of good params.
# A key each game with params takes (the games without take none).
TWX_KEY = {"cookingworld": "numLocations", "twc": "numLocations", "coin": "numLocations",
           "mapreader": "numLocations", "simonsays": "gameLength"}


def bad_params(name, params):
    """The built-in bad reset params for a known adapter, as overrides of `params`."""
    if name != "textworld_express" or "game" not in params:
        return []
    bad = [{"game": "no_such_game"}, {"game_params": "noSuchKey=1"}]
    key = TWX_KEY.get(params["game"])
    if key:
        bad += [{"game_params": v} for v in (key + "=abc", key + "=-1", key + "=99999999999", key)]
    if params["game"] == "mapreader":
        # In range, but the engine cannot make a map of one room (it throws).
        bad.append({"game_params": "numLocations=1"})
    return bad


def twx(game, game_params="", **more):
    """textworld_express reset params (step_limit 100: cookingworld's 11 rooms take up to 46)."""
    params = {"game": game, "game_params": game_params, "fold": "train", "step_limit": 100}
    return dict(params, **more)


# What --self-test plays, by the name an adapter gives in hello: reset params.
SELF_TESTS = {
    "textworld_express": [
        twx("cookingworld"),
        twx("cookingworld", "numLocations=1,numIngredients=2,numDistractorItems=2,"
                            "includeDoors=0,limitInventorySize=0"),
        twx("twc"),
        twx("twc", "numLocations=1,numItemsToPutAway=2,includeDoors=0,limitInventorySize=0"),
        twx("twc", "numLocations=3,numItemsToPutAway=4,includeDoors=1,limitInventorySize=1"),
        twx("twc", fold="dev"),
        twx("coin"),
        twx("coin", "numLocations=6,numDistractorItems=5,includeDoors=0,limitInventorySize=0"),
        twx("mapreader"),
        twx("arithmetic"),
        twx("sorting"),
        twx("simonsays"),
        twx("simonsays", "memorization=1"),
        twx("peckingorder"),
    ],
    "gym_frozen_lake": [{"map_name": "4x4"}, {"map_name": "8x8"}],
}


def run_protocol(args, params, reference=None):
    """Play the seeds through one adapter process. With `reference` (seed ->
    Episode, from a first process) each seed is played once, in reverse
    order, and must match it.
    """
    stats = {"episodes": 0, "successes": 0, "steps": [], "act_s": [], "reset_s": [],
             "stuck": 0, "not_ok": 0, "first": {}, "refused": []}
    adapter, caps, channels, stats["name"], stats["hello_s"] = open_adapter(args)
    try:
        if reference is None:
            overrides = [dict([kv]) for kv in args.bad_param] + bad_params(stats["name"], params)
            stats["refused"] = check_bad_params(adapter, args.seeds[0], params, overrides)
            plays = args.seeds * args.repeat
        else:
            plays = args.seeds[::-1]

        first_reset = None
        for i, seed in enumerate(plays):
            answer, ep = play_episode(adapter, seed, params, caps, channels, args.max_steps)
            if i == 0:
                stats["first_reset_s"] = ep.reset_s
            else:
                stats["reset_s"].append(ep.reset_s)
            if seed == args.seeds[0] and first_reset is None:
                first_reset = answer
            stats["act_s"].extend(ep.act_s)
            stats["stuck"] += ep.stuck
            stats["not_ok"] += ep.not_ok
            stats["episodes"] += 1
            stats["successes"] += bool(ep.success)
            stats["steps"].append(len(ep.actions))
            check_same(stats["first"], ep, reference)

        # More runs of each seed, to --expert-runs in all (not in the stats).
        if reference is None:
            for seed in args.seeds:
                for _ in range(args.expert_runs - args.repeat):
                    _, ep = play_episode(adapter, seed, params, caps, channels, args.max_steps)
                    check_same(stats["first"], ep)

        if caps.get("seeding"):
            again = adapter.request({"op": "reset", "seed": args.seeds[0], "params": params})
            check_step(again, "reset", caps, channels)
            for key in ("task", "observations", "valid_actions", "expert"):
                if again.get(key) != first_reset.get(key):
                    raise Violation("seeding: reset with seed %s again gives another %s"
                                    % (args.seeds[0], key))
        stats["close_s"] = close_adapter(adapter)
    except Violation as e:
        fail(adapter, e)
    return stats


def params_label(params):
    """A short name for a self-test's reset params."""
    if "game" in params:
        label = "%s %s" % (params["game"], params.get("game_params") or "(defaults)")
        if params.get("fold", "train") != "train":
            label += " fold=%s" % params["fold"]
        return label
    return json.dumps(params)


def self_test(args):
    """Every game of a known adapter: bad params refused, the expert the same
    over --expert-runs runs in one process and one more in another, and
    successful. Exits 1 unless all were.
    """
    runs = args.expert_runs
    episodes = collections.defaultdict(list)  # (config index, seed) -> [Episode]
    refused = []
    t0 = time.perf_counter()
    for process in (1, 2):
        adapter, caps, channels, name, _ = open_adapter(args)
        configs = SELF_TESTS.get(name)
        if configs is None:
            adapter.kill()
            print("no self-test for an adapter named %r (known: %s)"
                  % (name, ", ".join(SELF_TESTS)), file=sys.stderr)
            sys.exit(2)
        try:
            order = list(enumerate(configs))
            seeds = args.seeds
            if process == 2:  # another order, so that no engine state is shared
                order, seeds, runs = order[::-1], seeds[::-1], 1
            for i, params in order:
                if process == 1:
                    refused += check_bad_params(adapter, seeds[0], params, bad_params(name, params))
                for seed in seeds:
                    for _ in range(runs):
                        _, ep = play_episode(adapter, seed, params, caps, channels, args.max_steps)
                        episodes[(i, seed)].append(ep)
            close_adapter(adapter)
        except Violation as e:
            fail(adapter, e)

    print("self-test of %s: seeds %s, each played %d times in one process and once in "
          "another" % (name, seeds_label(args.seeds), args.expert_runs))
    width = max(len(params_label(c)) for c in configs)
    print("%-*s  %4s  %5s  %-9s  %s" % (width, "game", "seed", "steps", "identical", "success"))
    bad = []
    for i, params in enumerate(configs):
        for seed in args.seeds:
            eps = episodes[(i, seed)]
            same = all(trace(ep) == trace(eps[0]) for ep in eps)
            success = all(ep.success for ep in eps)
            print("%-*s  %4d  %5d  %-9s  %s" % (width, params_label(params), seed,
                                                len(eps[0].actions), "yes" if same else "NO",
                                                "yes" if success else "NO"))
            if not same:
                other = next(ep for ep in eps if trace(ep) != trace(eps[0]))
                bad.append("%s seed %d: not reproducible: %s"
                           % (params_label(params), seed, difference(other, eps[0])))
            if not success:
                bad.append("%s seed %d: the expert did not succeed" % (params_label(params), seed))
    for override, message in refused if args.verbose else refused[:1]:
        print("bad params %s -> op error: %s" % (json.dumps(override), message))
    n = sum(len(eps) for eps in episodes.values())
    if bad:
        print("self-test FAILED (%.1f s):" % (time.perf_counter() - t0))
        for line in bad:
            print("  " + line)
        sys.exit(1)
    print("self-test ok (%.1f s): %d game setups x %d seeds, %d episodes, every expert identical "
          "over its %d runs and successful; %d resets with bad params answered with op error"
          % (time.perf_counter() - t0, len(configs), len(args.seeds), n, args.expert_runs + 1,
             len(refused)))


def direct_worker(args):
    """Runs under PYTHON: the same expert episodes, textworld_express called directly."""
    t0 = time.perf_counter()
    from textworld_express import TextWorldExpressEnv

    t_import = time.perf_counter() - t0
    t0 = time.perf_counter()
    env = TextWorldExpressEnv(envStepLimit=args.step_limit)
    t_jvm = time.perf_counter() - t0
    t0 = time.perf_counter()
    env.load(gameName=args.game, gameParams=args.game_params or "")
    t_load = time.perf_counter() - t0
    stats = {"episodes": 0, "successes": 0, "steps": [], "step_s": [], "reset_s": [],
             "import_s": t_import, "jvm_s": t_jvm, "load_s": t_load}
    for seed in args.seeds * args.repeat:
        t = time.perf_counter()
        env.reset(seed=seed, gameFold=args.fold, generateGoldPath=True)
        gold = env.getGoldActionSequence()
        stats["reset_s"].append(time.perf_counter() - t)
        steps, success = 0, False
        for action in gold[: args.max_steps]:
            t = time.perf_counter()
            _, _, done, infos = env.step(action)
            stats["step_s"].append(time.perf_counter() - t)
            steps += 1
            success = bool(infos["tasksuccess"])
            if done:
                break
        stats["episodes"] += 1
        stats["successes"] += success
        stats["steps"].append(steps)
    env.close()
    print(json.dumps(stats))


def run_direct(args):
    argv = [args.python, os.path.abspath(__file__), args.python, args.adapter,
            "--game", args.game, "--game-params", args.game_params or "", "--fold", args.fold,
            "--seeds", ",".join(map(str, args.seeds)), "--max-steps", str(args.max_steps),
            "--step-limit", str(args.step_limit), "--repeat", str(args.repeat), "--direct-worker"]
    out = subprocess.run(argv, capture_output=True, text=True, timeout=600)
    if out.returncode != 0:
        print("direct run failed (code %s):\n%s" % (out.returncode, out.stderr[-3000:]),
              file=sys.stderr)
        sys.exit(2)
    return json.loads(out.stdout.strip().splitlines()[-1])


def mean(xs):
    return sum(xs) / len(xs) if xs else float("nan")


def seeds_label(seeds, repeat=1):
    if seeds == list(range(seeds[0], seeds[-1] + 1)):
        label = "%d..%d" % (seeds[0], seeds[-1])
    else:
        label = ",".join(map(str, seeds))
    return label + (" x%d" % repeat if repeat > 1 else "")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("python", help="the interpreter that runs the adapter")
    ap.add_argument("adapter", help="the adapter script")
    ap.add_argument("--game", help="params.game (textworld_express: twc, cookingworld, ...)")
    ap.add_argument("--game-params", help="params.game_params")
    ap.add_argument("--fold", default="train", help="params.fold (default train)")
    ap.add_argument("--step-limit", type=int, default=50, help="params.step_limit (default 50)")
    ap.add_argument("--param", action="append", type=parse_param, default=[],
                    metavar="KEY=VALUE", help="another reset param (VALUE parsed as JSON if it can be)")
    ap.add_argument("--bad-param", action="append", type=parse_param, default=[],
                    metavar="KEY=VALUE",
                    help="a reset param that must be refused with op error (one reset each)")
    ap.add_argument("--seeds", type=parse_seeds,
                    help="e.g. 0..49 or 0,3,7 (default 0..49; 0..4 with --self-test)")
    ap.add_argument("--repeat", type=int, default=1,
                    help="play the seeds this many times (steadier timings; default 1)")
    ap.add_argument("--expert-runs", type=int,
                    help="play each seed this many times at least; the expert must do the same "
                         "every time (default 2; 3 with --self-test)")
    ap.add_argument("--processes", type=int, default=1,
                    help="with 2 or more, play the seeds again in that many more fresh processes; "
                         "their experts must match the first's (default 1)")
    ap.add_argument("--self-test", action="store_true",
                    help="check every game of a known adapter (SELF_TESTS), in two processes")
    ap.add_argument("--timeout", type=float, default=30.0, help="seconds per message (default 30)")
    ap.add_argument("--max-steps", type=int, default=200, help="expert steps per episode at most")
    ap.add_argument("--min-success", type=float, default=0.0,
                    help="exit 1 if the expert's success rate is below this (0..1)")
    ap.add_argument("--direct", action="store_true",
                    help="also time the expert episodes with textworld_express called directly")
    ap.add_argument("--verbose", action="store_true", help="pass the adapter's stderr through")
    ap.add_argument("--direct-worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()

    if args.direct_worker:
        direct_worker(args)
        return
    if args.self_test:
        if args.game or args.game_params or args.param or args.bad_param or args.direct:
            ap.error("--self-test plays its own params (SELF_TESTS): it takes no --game, "
                     "--game-params, --param, --bad-param or --direct")
        args.seeds = args.seeds or parse_seeds("0..4")
        args.expert_runs = args.expert_runs or 3
        self_test(args)
        return
    args.seeds = args.seeds or parse_seeds("0..49")
    args.expert_runs = args.expert_runs or 2
    if args.direct and not args.game:
        ap.error("--direct needs --game")

    params = {}
    if args.game is not None:
        params["game"] = args.game
    if args.game_params is not None:
        params["game_params"] = args.game_params
    if args.game is not None:
        params["fold"] = args.fold
        params["step_limit"] = args.step_limit
    params.update(dict(args.param))

    p = run_protocol(args, params)
    for _ in range(args.processes - 1):
        run_protocol(args, params, reference=p["first"])
    label = args.game or p["name"]
    extra = ", ".join("%s=%s" % kv for kv in params.items() if kv[0] not in ("game",))
    rate = p["successes"] / p["episodes"]
    runs = max(args.expert_runs, args.repeat)
    print("%s [%s] seeds %s: protocol ok; expert success %d/%d (%.1f%%), mean steps %.2f; "
          "act %.3f ms/step, reset %.3f ms (first reset %.3f s), hello %.3f s, close %.3f s; "
          "expert identical over %d run%s of each seed%s; %d bad resets answered with op error%s"
          % (label, extra, seeds_label(args.seeds, args.repeat), p["successes"], p["episodes"], 100 * rate,
             mean(p["steps"]), 1000 * mean(p["act_s"]), 1000 * mean(p["reset_s"]),
             p["first_reset_s"], p["hello_s"], p["close_s"], runs, "" if runs == 1 else "s",
             " and in %d more process%s" % (args.processes - 1, "" if args.processes == 2 else "es")
             if args.processes > 1 else "", len(p["refused"]),
             "".join([", %d stuck (expert null before done)" % p["stuck"] if p["stuck"] else "",
                      ", %d expert acts not ok" % p["not_ok"] if p["not_ok"] else ""])))
    if args.verbose:
        for override, message in p["refused"]:
            print("bad params %s -> op error: %s" % (json.dumps(override), message))
    if args.direct:
        d = run_direct(args)
        overhead = mean(p["act_s"]) - mean(d["step_s"])
        print("%s direct (no protocol): expert success %d/%d, mean steps %.2f; step %.3f ms/step, "
              "reset %.3f ms; JVM start %.3f s, import %.3f s, load %.3f s | "
              "protocol %.3f ms/step vs direct %.3f ms/step: overhead %.3f ms/step (x%.2f)"
              % (label, d["successes"], d["episodes"], mean(d["steps"]), 1000 * mean(d["step_s"]),
                 1000 * mean(d["reset_s"]), d["jvm_s"], d["import_s"], d["load_s"],
                 1000 * mean(p["act_s"]), 1000 * mean(d["step_s"]), 1000 * overhead,
                 mean(p["act_s"]) / mean(d["step_s"])))
    if rate < args.min_success:
        print("expert success %.3f is below --min-success %.3f" % (rate, args.min_success))
        sys.exit(1)


if __name__ == "__main__":
    main()
