# Any OpenAI-compatible server, continuing the prompt (`/v1/completions`).
# Base URL: this file, overridden by OPENAI_BASE_URL, overridden by --base-url.
# The key comes from the variable named by api_key_env (default OPENAI_API_KEY).
kind: planner
name: openai_completions
type: openai
base_url: https://api.openai.com/v1
model: gpt-3.5-turbo-instruct
mode: completions
temperature: 0
max_tokens: 64
api_key_env: OPENAI_API_KEY
timeout_s: 60
attempts: 5
