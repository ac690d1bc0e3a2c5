"""Log-likelihoods of options after prompts, computed with the llama_cpp Python
API directly (no server, none of its logprob code): the reference that
monologue's SayCan scoring is checked against.

    python reference_scores.py --model MODEL.gguf < cases.json > scores.json

cases.json: {"cases": [{"prompt": "...", "options": ["...", ...]}, ...]}
scores.json: {"scores": [[logprob, ...], ...]}, one list per case.

Each option is scored as the server scores it: prompt + option tokenized as
one text, and the logprobs of the tokens that start at or after the end of
the prompt summed, token i scored by the logits after token i-1.
"""

import argparse
import json
import sys

import numpy as np
from llama_cpp import Llama


def log_softmax(logits: np.ndarray) -> np.ndarray:
    m = logits.max()
    return logits - m - np.log(np.exp(logits - m).sum())


def score(llm: Llama, prompt: str, option: str) -> float:
    tokens = llm.tokenize((prompt + option).encode("utf-8"), add_bos=True, special=True)
    llm.reset()
    llm.eval(tokens)
    logits = llm.scores[: len(tokens)]
    start = len(prompt)
    total = 0.0
    for i in range(1, len(tokens)):
        offset = len(llm.detokenize(tokens[:i]).decode("utf-8", errors="ignore"))
        if offset >= start:
            total += float(log_softmax(logits[i - 1].astype(np.float64))[tokens[i]])
    return total


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", required=True)
    args = ap.parse_args()
    cases = json.load(sys.stdin)["cases"]
    llm = Llama(model_path=args.model, n_ctx=4096, n_threads=2, logits_all=True, verbose=False)
    out = [[score(llm, c["prompt"], o) for o in c["options"]] for c in cases]
    json.dump({"scores": out}, sys.stdout)


if __name__ == "__main__":
    main()
