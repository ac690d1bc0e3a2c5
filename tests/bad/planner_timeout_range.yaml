kind: planner
name: planner_timeout_range
type: openai
base_url: http://127.0.0.1:9/v1
model: m
timeout_s: 1e300
backoff_ms: 99999999999
