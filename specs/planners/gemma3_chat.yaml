# Gemma 3 270M on `/v1/chat/completions` (its own chat template): the
# few-shot transcript laid out as turns, the robot's lines as the model's
# own, and the reply constrained to a JSON object of the next line (a JSON
# Schema, in llama-cpp-python's `response_format` style), rendered back to
# the line.
kind: planner
name: gemma3_chat
type: openai
base_url: http://127.0.0.1:8766/v1
model: gemma3
mode: chat
system: "You are the planner of a robot. Answer with the robot's next line only."
messages: turns
constrain: json_schema
schema_style: llama_cpp
temperature: 0
max_tokens: 96
timeout_s: 120
attempts: 3
max_parallel: 1
