# Any OpenAI-compatible server, the prompt sent as chat messages
# (`/v1/chat/completions`); the first line of the reply is the completion.
kind: planner
name: openai_chat
type: openai
base_url: https://api.openai.com/v1
model: gpt-4o-mini
mode: chat
temperature: 0
max_tokens: 64
timeout_s: 60
attempts: 5
