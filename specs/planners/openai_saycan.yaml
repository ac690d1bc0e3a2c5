# SayCan-style scoring: every candidate action line is ranked by its
# log-likelihood (completions with echo and logprobs) times the env's
# affordance; the best one is the step.
kind: planner
name: openai_saycan
type: openai
base_url: https://api.openai.com/v1
model: davinci-002
mode: completions
scoring: true
score_max_tokens: 0
temperature: 0
timeout_s: 60
attempts: 5
