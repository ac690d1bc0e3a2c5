# SmolLM2-135M-Instruct on the local llama-cpp-python server, the prompt sent
# as chat messages (`/v1/chat/completions`, the model's ChatML template); the
# first line of the reply is the completion.
kind: planner
name: smollm2_chat
type: openai
base_url: http://127.0.0.1:8765/v1
model: smollm2
mode: chat
temperature: 0
max_tokens: 48
timeout_s: 120
attempts: 3
# The server decodes one request at a time, and a prompt's logits depend
# slightly on what it decoded before (tokens generated one by one round
# differently from a batch): one episode at a time keeps runs reproducible.
max_parallel: 1
