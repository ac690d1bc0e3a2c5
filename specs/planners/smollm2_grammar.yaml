# SmolLM2-135M continuing the prompt, constrained to the format's language
# of the next line: a GBNF grammar of the Plan node's forms with this
# step's objects, locations and drawers, in llama.cpp's `grammar` field
# (see `monologue grammar TASK`). Every reply is a line the format parses.
kind: planner
name: smollm2_grammar
type: openai
base_url: http://127.0.0.1:8765/v1
model: smollm2
mode: completions
constrain: grammar
temperature: 0
max_tokens: 48
timeout_s: 120
attempts: 3
max_parallel: 1
