# SmolLM2-135M-Instruct on the local llama-cpp-python server
# (scripts/local-llm.sh start): the prompt continued by `/v1/completions` up
# to the format's stop strings (one prompt per request; the server rejects
# prompt lists). Temperature 0 is deterministic on this server.
kind: planner
name: smollm2_completions
type: openai
base_url: http://127.0.0.1:8765/v1
model: smollm2
mode: completions
temperature: 0
max_tokens: 48
timeout_s: 120
attempts: 3
# The server decodes one request at a time, and a prompt's logits depend
# slightly on what it decoded before (tokens generated one by one round
# differently from a batch): one episode at a time keeps runs reproducible.
max_parallel: 1
