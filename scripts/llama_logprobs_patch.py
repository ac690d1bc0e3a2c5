"""Fixes the echoed prompt logprobs of llama-cpp-python 0.3.36 for models
without a BOS token (llama-cpp-python issue #1983), and makes them fast.

With `echo: true`, `Llama._create_completion` pairs token i of the prompt with
the logits computed *after* token i (the distribution of token i+1). When the
prompt starts with a BOS token that token is dropped first, which restores
the alignment; for models with no BOS token (SmolLM2) every echoed logprob is
the probability of the token repeating itself. The fix pairs token i with the
logits after token i-1 when no BOS token was dropped.

The same loop sorted the whole vocabulary (49,152 entries for SmolLM2) in
Python for every echoed token to find the top `logprobs`, about 37 ms per
prompt token; an argpartition gives the same top entries.

    python llama_logprobs_patch.py apply    patch the installed llama_cpp (idempotent, keeps a .orig)
    python llama_logprobs_patch.py revert   restore the .orig
    python llama_logprobs_patch.py status   print patched / unpatched
"""

import importlib.util
import pathlib
import shutil
import sys

# (name, the code as shipped, the code patched); each applied once.
PATCHES = [
    (
        "#1983: echoed logprobs shifted by one without a BOS token",
        "            all_logprobs = Llama.logits_to_logprobs(self._scores)[token_offset:]\n",
        "            all_logprobs = Llama.logits_to_logprobs(self._scores)\n"
        "            # monologue patch (llama-cpp-python #1983): with no BOS token dropped,\n"
        "            # echoed token i is scored by the logits after token i-1.\n"
        "            if echo and not (len(prompt_tokens) > 0 and prompt_tokens[0] == self.token_bos()):\n"
        "                all_logprobs = np.concatenate([all_logprobs[:1], all_logprobs[:-1]])\n"
        "            all_logprobs = all_logprobs[token_offset:]\n",
    ),
    (
        "speed: top logprobs by argpartition, not a Python sort of the vocabulary per token",
        "                sorted_logprobs = list(\n"
        "                    sorted(\n"
        "                        zip(logprobs_token, range(len(logprobs_token))), reverse=True\n"
        "                    )\n"
        "                )\n",
        "                # monologue patch (speed): the top `logprobs` entries only.\n"
        "                _top = np.argpartition(logprobs_token, -logprobs)[-logprobs:]\n"
        "                sorted_logprobs = sorted(\n"
        "                    ((logprobs_token[i], int(i)) for i in _top), reverse=True\n"
        "                )\n",
    ),
]
MARK = "# monologue patch"


def llama_py() -> pathlib.Path:
    spec = importlib.util.find_spec("llama_cpp")
    if spec is None or spec.origin is None:
        sys.exit("llama_cpp is not installed in this Python")
    return pathlib.Path(spec.origin).parent / "llama.py"


def main() -> None:
    action = sys.argv[1] if len(sys.argv) > 1 else "status"
    path = llama_py()
    text = path.read_text()
    backup = path.with_suffix(".py.orig")
    if action == "status":
        print("patched" if MARK in text else "unpatched")
    elif action == "apply":
        if MARK in text:
            print(f"local-llm: {path} already patched", file=sys.stderr)
            return
        for name, original, patched in PATCHES:
            if text.count(original) != 1:
                sys.exit(f"{path}: the code for {name!r} was not found; is this llama-cpp-python 0.3.36?")
            text = text.replace(original, patched)
        shutil.copyfile(path, backup)
        path.write_text(text)
        for name, _, _ in PATCHES:
            print(f"local-llm: patched {path.name}: {name}", file=sys.stderr)
    elif action == "revert":
        if backup.exists():
            shutil.copyfile(backup, path)
            print(f"local-llm: restored {path}", file=sys.stderr)
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
