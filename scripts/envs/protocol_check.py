#!/usr/bin/env python3
"""Self-test of an adapter for monologue's process protocol (docs/process-env.md).

    protocol_check.py PYTHON ADAPTER [--game twc --game-params "..."] [--fold train]
                      [--seeds 0..49] [--param KEY=VALUE ...] [--timeout 30] [--direct]

Starts `PYTHON ADAPTER` as a subprocess and speaks the protocol to it: hello,
a malformed line and an unknown op (both must be answered with op "error"),
then for each seed a reset and the expert's actions until done, then the
first seed again (with seeding, the same seed must give the same start), then
close (the program must exit within a second). Every answer is checked: one
JSON object per line, the right op, the fields the protocol names with the
right types, every channel hello declared, the expert's action among the
valid actions. Prints one summary line per game (expert success rate, mean
steps, seconds per act) and exits 1 on any protocol violation.

--direct also plays the same expert episodes calling textworld_express in a
process of its own (PYTHON, no protocol) and prints the mean seconds per
step of both: the per-step overhead of the protocol. It needs --game.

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


def run_protocol(args, params):
    stats = {"episodes": 0, "successes": 0, "steps": [], "act_s": [], "reset_s": [],
             "stuck": 0, "not_ok": 0}
    t0 = time.perf_counter()
    try:
        adapter = Adapter([args.python, args.adapter], args.timeout, args.verbose)
    except OSError as e:
        print("cannot start %s %s: %s" % (args.python, args.adapter, e), file=sys.stderr)
        sys.exit(2)
    try:
        hello = adapter.request({"op": "hello", "protocol": 1, "monologue": "protocol_check"})
        stats["hello_s"] = time.perf_counter() - t0
        caps, channels = check_hello(hello)
        stats["name"] = hello["name"]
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

        first_reset = None
        for i, seed in enumerate(args.seeds * args.repeat):
            t = time.perf_counter()
            answer = adapter.request({"op": "reset", "seed": seed, "params": params})
            dt = time.perf_counter() - t
            expert = check_step(answer, "reset", caps, channels)
            if i == 0:
                stats["first_reset_s"] = dt
                first_reset = answer
            else:
                stats["reset_s"].append(dt)
            steps, done, success = 0, answer["done"], answer["success"]
            while not done and steps < args.max_steps:
                if expert is None:
                    stats["stuck"] += 1
                    break
                t = time.perf_counter()
                answer = adapter.request({"op": "act", "action": {
                    "skill": "command", "args": {"command": expert}, "text": expert}})
                stats["act_s"].append(time.perf_counter() - t)
                steps += 1
                expert = check_step(answer, "act", caps, channels)
                if not answer["ok"]:
                    stats["not_ok"] += 1
                done, success = answer["done"], answer["success"]
            stats["episodes"] += 1
            stats["successes"] += bool(success)
            stats["steps"].append(steps)

        if caps.get("seeding"):
            again = adapter.request({"op": "reset", "seed": args.seeds[0], "params": params})
            check_step(again, "reset", caps, channels)
            for key in ("task", "observations", "valid_actions", "expert"):
                if again.get(key) != first_reset.get(key):
                    raise Violation("seeding: reset with seed %s again gives another %s"
                                    % (args.seeds[0], key))
        stats["close_s"] = adapter.close()
        if stats["close_s"] is None:
            raise Violation("the adapter did not exit within 1 s of close")
        stats["exit_code"] = adapter.proc.returncode
        if adapter.proc.returncode != 0:
            raise Violation("the adapter exited with code %s after close" % adapter.proc.returncode)
    except Violation as e:
        adapter.kill()
        print("PROTOCOL VIOLATION: %s" % e)
        if adapter.stderr_tail:
            print("adapter stderr (last lines):")
            for line in adapter.stderr_tail:
                print("  | " + line)
        sys.exit(1)
    return stats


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
    ap.add_argument("--seeds", type=parse_seeds, default=parse_seeds("0..49"),
                    help="e.g. 0..49 or 0,3,7 (default 0..49)")
    ap.add_argument("--repeat", type=int, default=1,
                    help="play the seeds this many times (steadier timings; default 1)")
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
    label = args.game or p["name"]
    extra = ", ".join("%s=%s" % kv for kv in params.items() if kv[0] not in ("game",))
    rate = p["successes"] / p["episodes"]
    print("%s [%s] seeds %s: protocol ok; expert success %d/%d (%.1f%%), mean steps %.2f; "
          "act %.3f ms/step, reset %.3f ms (first reset %.3f s), hello %.3f s, close %.3f s%s"
          % (label, extra, seeds_label(args.seeds, args.repeat), p["successes"], p["episodes"], 100 * rate,
             mean(p["steps"]), 1000 * mean(p["act_s"]), 1000 * mean(p["reset_s"]),
             p["first_reset_s"], p["hello_s"], p["close_s"],
             "".join([", %d stuck (expert null before done)" % p["stuck"] if p["stuck"] else "",
                      ", %d expert acts not ok" % p["not_ok"] if p["not_ok"] else ""])))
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
