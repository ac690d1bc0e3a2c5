#!/usr/bin/env python3
"""TextWorldExpress behind monologue's process protocol (docs/process-env.md).

One JSON request per line on stdin, one JSON answer per line on stdout;
logs go to stderr only. One process serves many episodes: the JVM that
runs the game engine starts at the first reset and is kept, and a game is
loaded again only when `game` or `game_params` change.

reset params:
  game         cookingworld, twc, coin, mapreader, arithmetic, sorting,
               simonsays or peckingorder (default twc)
  game_params  TextWorldExpress's gameParams string, e.g.
               "numLocations=1,numItemsToPutAway=2,includeDoors=0,limitInventorySize=0"
               (the keys each game takes and their ranges: GAME_PARAMS)
  fold         train | dev | test (default train)
  step_limit   the episode is done after this many actions (default 50)

A reset the engine cannot play (an unknown game, a game_params key the game
does not take, a value that is not an integer or out of range, or a game
the engine fails to make for that seed) is answered with op "error", never
with an episode.

The expert is reproducible: the same seed, params and actions give the
same expert. For most games it is the engine's gold path, which the engine
computes from the seed. Coin Collector's and TWC's gold paths are random
walks the engine seeds from the clock, so for those two the adapter
computes the expert's next action itself from what the game shows
(CoinExpert, TwcExpert).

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
from collections import deque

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

# The games and the gameParams keys each takes, with the values the engine
# (1.1.0) accepts: (lowest, highest). The engine would take any integer for
# the 0/1 switches (all but 1 meaning 0) and, given a value it cannot parse,
# starts no game and says so only in the first observation; the adapter
# answers such a reset with an error instead. mapreader's engine may still
# fail for some seeds with few locations (its error is answered as well).
SWITCH = (0, 1)
GAME_PARAMS = {
    "cookingworld": {"numLocations": (1, 11), "numDistractorItems": (0, 10),
                     "numIngredients": (1, 5), "includeDoors": SWITCH,
                     "limitInventorySize": SWITCH},
    "twc": {"numLocations": (1, 3), "numItemsToPutAway": (1, 4),
            "includeDoors": SWITCH, "limitInventorySize": SWITCH},
    "coin": {"numLocations": (1, 11), "numDistractorItems": (0, 10),
             "includeDoors": SWITCH, "limitInventorySize": SWITCH},
    "mapreader": {"numLocations": (1, 50), "maxDistanceApart": (1, 8),
                  "maxDistractorItemsPerLocation": (0, 3), "includeDoors": SWITCH,
                  "limitInventorySize": SWITCH},
    "arithmetic": {},
    "sorting": {},
    "simonsays": {"gameLength": (1, 1000), "numDistractors": (0, 5),
                  "memorization": SWITCH, "verbose": SWITCH},
    "peckingorder": {},
}

# Games whose gold path the engine makes with an unseeded random walk (a
# new one at every reset): their expert is the adapter's own (own_expert).
# The other games' gold paths depend only on the seed and the params.
OWN_EXPERT_GAMES = ("coin", "twc")

# The fold names of the engine's TWC data file (twc_objects.folds.json).
DATA_FOLDS = {"train": "train", "dev": "valid", "test": "test"}

DIRECTIONS = ("north", "south", "east", "west")  # the order the experts try them in
OPPOSITE = {"north": "south", "south": "north", "east": "west", "west": "east"}
GRID_STEP = {"north": (0, 1), "south": (0, -1), "east": (1, 0), "west": (-1, 0)}

# A room's look text: "You are in the kitchen. <what is in it>. \nTo the
# North you see the corridor. Through an open wood door, to the East you see
# the pantry. To the West you see a closed frosted-glass door. "
ROOM_RE = re.compile(r"\s*You are in the ([^.]+)\.")
EXIT_RE = re.compile(
    r"to the (north|south|east|west) you see (?:the ([^.]+)\.|a closed )", re.IGNORECASE
)


def log(*parts):
    print("[textworld_express_env]", *parts, file=sys.stderr, flush=True)


# What an observation says when the game says nothing (docs/process-env.md).
NOTHING = "(nothing)"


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
        self.own = None  # the adapter's own expert (CoinExpert, TwcExpert) or None: the gold path
        self.usual_places = {}  # fold -> TWC's usual places of objects (the engine's data)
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
        self.loaded_ok = False  # until this reset succeeds, no act
        params = req.get("params") or {}
        if not isinstance(params, dict):
            raise ValueError("reset: params must be an object")
        game = str(params.get("game", "twc"))
        if game not in GAME_PARAMS:
            raise ValueError("reset: unknown game %r (games: %s)" % (game, ", ".join(GAME_PARAMS)))
        game_params = params.get("game_params") or ""
        if not isinstance(game_params, str):
            raise ValueError("reset: game_params must be a string like "
                             "\"numLocations=1,includeDoors=0\" (got %r)" % (game_params,))
        game_params = check_game_params(game, game_params)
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
        self.own = self.own_expert(game, fold)
        if self.own is not None:
            self.own.observe("", infos, self.valid)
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
        # The games with an expert of their own need no gold path (theirs is
        # a random walk); the game itself is the same with or without one.
        with_gold = game not in OWN_EXPERT_GAMES
        try:
            obs, infos = env.reset(seed=seed, gameFold=fold, generateGoldPath=with_gold)
        except Exception as e:  # noqa: BLE001
            if type(e).__name__ != "Py4JJavaError":
                raise
            # The engine threw while making the game (mapreader with few
            # locations, for some seeds): say which, without the Java trace.
            raise RuntimeError("reset: the engine could not make %s %r for seed %d: %s"
                               % (game, game_params, seed, java_message(e))) from None
        refused = engine_refusal(obs, infos)
        if refused:
            # Loaded but not playable: load it again at the next reset.
            self.loaded = None
            raise RuntimeError("reset: the engine started no game (%s %r, seed %d): %s"
                               % (game, game_params, seed, refused))
        gold = [str(a) for a in env.getGoldActionSequence()] if with_gold else []
        if gold and gold[0].startswith("ERROR"):
            log("no gold path:", gold[0])
            gold = []
        return obs, infos, gold

    def own_expert(self, game, fold):
        """A new expert of the adapter's own for this episode, or None for the gold path."""
        if game == "coin":
            return CoinExpert()
        if game == "twc":
            if fold not in self.usual_places:
                self.usual_places[fold] = load_usual_places(fold)
            return TwcExpert(self.usual_places[fold])
        return None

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
        if self.own is not None:
            self.own.observe(command, infos, self.valid)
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
        if self.own is not None:
            action = self.own.next_action(self.valid)
            if action is not None and action not in self.valid:
                log("own expert proposed %r, not a valid action: no expert" % action)
                return None
            return action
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
        # A text is never empty (the protocol's rule: the transcript shows
        # it and reads it back); simonsays has no look or inventory text.
        return {
            "observation": {"message": one_line(obs) or NOTHING},
            "look": {"message": one_line(infos.get("look")) or NOTHING},
            "inventory": {"message": one_line(infos.get("inventory")) or NOTHING},
        }


def is_py4j_error(e):
    """Whether the connection to the JVM is lost (not: the engine refused a call)."""
    return type(e).__name__ == "Py4JNetworkError"


def java_message(e):
    """The first line of a Py4JJavaError's Java exception ("java.lang.X: message")."""
    try:
        return one_line(str(e.java_exception.toString()))
    except Exception:  # noqa: BLE001 - the JVM may be gone
        return one_line(str(e).splitlines()[0] if str(e) else type(e).__name__)


def check_game_params(game, text):
    """The gameParams string for the engine, checked against GAME_PARAMS.

    Raises ValueError for a part that is not KEY=VALUE, a key the game does
    not take or gives twice, a value that is not an integer or out of range.
    Returns the params as "key=value,..." in the order given ("" for none).
    """
    known = GAME_PARAMS[game]
    taken = {}
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue  # the engine skips empty parts too
        key, eq, value = (x.strip() for x in part.partition("="))
        if not eq or not key or "=" in value:
            raise ValueError("reset: game_params: %r is not KEY=VALUE" % part)
        if key not in known:
            raise ValueError("reset: game_params: %s takes no %r (it takes: %s)"
                             % (game, key, ", ".join(known) or "no params"))
        if key in taken:
            raise ValueError("reset: game_params: %r is given twice" % key)
        # What the engine parses (a Java int): digits with an optional sign.
        if not re.fullmatch(r"[+-]?[0-9]+", value):
            raise ValueError("reset: game_params: %s=%r is not an integer" % (key, value))
        lo, hi = known[key]
        n = int(value)
        if not lo <= n <= hi:
            allowed = "0 or 1" if (lo, hi) == SWITCH else "%d..%d" % (lo, hi)
            raise ValueError("reset: game_params: %s must be %s for %s (got %s)"
                             % (key, allowed, game, value))
        taken[key] = n
    return ",".join("%s=%d" % kv for kv in taken.items())


def engine_refusal(obs, infos):
    """The engine's error text when a reset started no game, else None.

    The engine answers such a reset like a game: its observation is "ERROR:
    Game generator is not initialized. ..." and its task "Task description
    unavailable -- game is not initialized."
    """
    text = one_line(obs)
    task = one_line(infos.get("taskDescription"))
    if text.startswith("ERROR") or "not initialized" in task:
        return text or task
    return None


# --- experts of the adapter's own -------------------------------------------
#
# Coin Collector and TWC, whose gold paths are random walks. Each expert
# learns only from what the game answers after each action (the look text,
# the inventory text, the valid actions), so what it says is a function of
# the seed and the actions taken; where it has a choice it takes the first
# in a fixed order (DIRECTIONS, sorted names). It answers with valid actions
# only, and None when it knows nothing left to do.


def parse_look(look):
    """(room, description, exits) from a look text, or (None, "", {}).

    exits maps a direction to the room seen there, or None behind a closed
    door. The exits are on the text's last line, after what the room holds.
    """
    text = str(look or "")
    m = ROOM_RE.match(text)
    if not m:
        return None, "", {}
    description, _, exit_line = text.rpartition("\n")
    if not description:
        description, exit_line = text, ""
    exits = {d.lower(): (room.strip() if room else None) for d, room in EXIT_RE.findall(exit_line)}
    return m.group(1).strip(), description, exits


class HouseMap:
    """The rooms seen so far and how they connect.

    The engine lays rooms on a grid (a door or opening to the North of one
    room is one to the South of the next), so each room gets a grid
    position, and a closed door leads to the room already known at the next
    position, if there is one.
    """

    def __init__(self):
        self.here = None
        self.exits = {}  # room -> {direction: neighbour, None if behind a closed door}
        self.closed = {}  # room -> directions with a closed door, when last there
        self.description = {}  # room -> its look text (the rooms the player has been in)
        self.pos = {}  # room -> (x, y), the first room at (0, 0)

    def observe(self, look, command):
        room, description, exits = parse_look(look)
        if room is None:
            return
        before, self.here = self.here, room
        self.description[room] = description
        self.closed[room] = {d for d, n in exits.items() if n is None}
        known = self.exits.setdefault(room, {})
        for d, n in exits.items():
            known[d] = n or known.get(d)
        # A move that changed rooms shows what lies behind a door both ways.
        if before not in (None, room) and command.startswith("move "):
            d = command[len("move "):]
            if d in OPPOSITE:
                self.exits.setdefault(before, {})[d] = room
                known[OPPOSITE[d]] = before
        self.place()

    def place(self):
        """Grid positions of the rooms, and the rooms behind closed doors they give."""
        if not self.pos:
            self.pos[self.here] = (0, 0)
        grew = True
        while grew:
            grew = False
            for room, exits in self.exits.items():
                for d, n in exits.items():
                    if room in self.pos and n is not None and n not in self.pos:
                        x, y = self.pos[room]
                        self.pos[n] = (x + GRID_STEP[d][0], y + GRID_STEP[d][1])
                        grew = True
        at = {p: room for room, p in self.pos.items()}
        for room, exits in self.exits.items():
            for d, n in exits.items():
                if n is None and room in self.pos:
                    x, y = self.pos[room]
                    exits[d] = at.get((x + GRID_STEP[d][0], y + GRID_STEP[d][1]))

    def route(self, wanted=lambda room: False):
        """The first action toward the nearest room the player has not been
        in, or that wanted(room) accepts: breadth first over the known rooms,
        directions in DIRECTIONS order. A closed door on the way is opened
        first. None when there is no such room.
        """
        if self.here is None:
            return None
        first = {self.here: None}  # room -> the first direction from here on the way to it
        queue = deque([self.here])
        while queue:
            room = queue.popleft()
            for d in DIRECTIONS:
                if d not in self.exits.get(room, {}):
                    continue
                n = self.exits[room][d]
                way = first[room] or d
                if n is None:  # behind a closed door: not seen yet
                    return self.go(way)
                if n in first:
                    continue
                first[n] = way
                if n not in self.description or wanted(n):
                    return self.go(way)
                queue.append(n)
        return None

    def go(self, d):
        return ("open door to " if d in self.closed.get(self.here, ()) else "move ") + d


class CoinExpert:
    """Coin Collector: take the coin if it is here, else go to the nearest
    room not seen yet (HouseMap.route). The coin lies in plain sight in one
    room, so this visits rooms until it is found.
    """

    def __init__(self):
        self.house = HouseMap()

    def observe(self, command, infos, valid):
        self.house.observe(infos.get("look"), command)

    def next_action(self, valid):
        if "take coin" in valid:
            return "take coin"
        return self.house.route()


def carried(inventory):
    """The names of the things in an inventory text ("Inventory: \n  a scarf\n  an apple\n")."""
    names = []
    for line in str(inventory or "").splitlines()[1:]:
        line = line.strip()
        for article in ("a ", "an "):
            if line.startswith(article):
                names.append(line[len(article):])
                break
    return names


def mentions(description, thing):
    """Whether a room's description names a piece of furniture: "a desk, that
    has ...", "a wardrobe that is closed", "an open fridge, that is empty".
    """
    pattern = r"\b(?:a|an) (?:open )?%s(?:,| that|\.)" % re.escape(thing)
    return re.search(pattern, description, re.IGNORECASE) is not None


def load_usual_places(fold):
    """Object name -> its usual places, from the data file the engine reads
    TWC's objects and canonical locations from (twc_objects.folds.json, next
    to the JAR; its folds are train, valid and test).
    """
    import textworld_express

    path = os.path.join(os.path.dirname(textworld_express.__file__), "twc_objects.folds.json")
    with open(path, encoding="utf-8") as f:
        records = json.load(f)[DATA_FOLDS[fold]]
    # As the engine reads it: by the record's name, a later record winning.
    return {r["name"]: list(r["locations"]) for r in records.values()}


class TwcExpert:
    """TWC: put each object that is out of place into one of its usual places.

    An object is in place once the player has put it in one of its usual
    places (TWC starts every object on a floor, and only the player moves
    them). Here it takes what is out of place, then puts what it carries in
    a usual place (opening it first), then goes to the nearest room with
    something to do: a usual place of something carried, an object left out
    of place, or a room not seen yet.
    """

    def __init__(self, usual):
        self.usual = usual  # object -> its usual places, in the data file's order
        self.house = HouseMap()
        self.held = []
        self.where = {}  # object -> (container or None, room) where last seen; room None: carried
        self.no_place = set()  # (room, object): the room has no usual place of the object

    def observe(self, command, infos, valid):
        self.house.observe(infos.get("look"), command)
        here = self.house.here
        held, self.held = self.held, carried(infos.get("inventory"))
        for obj in held:
            put = "put %s in " % obj
            if obj not in self.held and command.startswith(put):
                self.where[obj] = (command[len(put):], here)
        for obj in self.held:
            self.where[obj] = (None, None)
            if not any(("put %s in %s" % (obj, p)) in valid or ("open " + p) in valid
                       for p in self.usual.get(obj, ())):
                self.no_place.add((here, obj))
        for action in valid:
            if action.startswith("take "):
                obj = action[len("take "):]
                if self.where.get(obj, (None, None))[1] != here:
                    self.where[obj] = (None, here)

    def in_place(self, obj):
        place, room = self.where.get(obj, (None, None))
        return room is not None and place in self.usual.get(obj, ())

    def next_action(self, valid):
        here = self.house.here
        for action in valid:  # sorted
            if action.startswith("take "):
                obj = action[len("take "):]
                if obj in self.usual and not self.in_place(obj):
                    return action
        for obj in sorted(self.held):
            for place in self.usual.get(obj, ()):
                if "put %s in %s" % (obj, place) in valid:
                    return "put %s in %s" % (obj, place)
            for place in self.usual.get(obj, ()):
                if "open " + place in valid:
                    return "open " + place
        # Out of place in a closed container here (put there, then closed).
        for obj in sorted(self.where):
            place, room = self.where[obj]
            if room == here and place and not self.in_place(obj) and "open " + place in valid:
                return "open " + place

        def wanted(room):
            for obj in self.held:
                if (room, obj) not in self.no_place and any(
                        mentions(self.house.description[room], p) for p in self.usual.get(obj, ())):
                    return True
            return any(r == room and not self.in_place(o) for o, (_, r) in self.where.items())

        return self.house.route(wanted)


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
