# Gemma 3 270M, SayCan-style: every candidate action line scored by its
# echoed log-likelihood (`echo: true, logprobs: 1`) times the env's
# affordance. Gemma has a BOS token, so the echoed-logprob shift of
# llama-cpp-python #1983 does not apply; score_max_tokens: 1 because this
# server reads `max_tokens: 0` as unlimited.
kind: planner
name: gemma3_saycan
type: openai
base_url: http://127.0.0.1:8766/v1
model: gemma3
mode: completions
scoring: true
score_max_tokens: 1
temperature: 0
timeout_s: 120
attempts: 3
max_parallel: 1
