# SmolLM2-135M-Instruct on the local llama-cpp-python server, SayCan-style:
# every candidate action line is scored by its echoed log-likelihood
# (`echo: true, logprobs: 1`) times the env's affordance.
# - score_max_tokens: 1, because this server reads `max_tokens: 0` as
#   "unlimited"; the one generated token is dropped by its text offset.
# - The server must be patched for llama-cpp-python #1983 (echoed logprobs
#   shifted by one token for models without a BOS token, which SmolLM2 is);
#   scripts/local-llm.sh does, and the planner refuses a server that is not.
kind: planner
name: smollm2_saycan
type: openai
base_url: http://127.0.0.1:8765/v1
model: smollm2
mode: completions
scoring: true
score_max_tokens: 1
temperature: 0
timeout_s: 120
attempts: 3
# The server decodes one request at a time, and a prompt's logits depend
# slightly on what it decoded before (tokens generated one by one round
# differently from a batch): one episode at a time keeps runs reproducible.
max_parallel: 1
