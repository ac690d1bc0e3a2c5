# A planner that knows only what the prompt shows: the scene at the start,
# the instruction's meaning (the task goal) and the feedback lines since.
# Follows the paper's protocol: re-tries failed actions when success feedback
# is on, redoes undone sub-goals when scene feedback is on, and assumes every
# action worked when feedback is off. Offline, deterministic.
kind: planner
name: text_feedback
type: text_feedback
