# A relative program path that names no file next to this env.
kind: env
name: missing_program
backend: process
process:
  command: ["python3", "./no_such_adapter.py"]
skills:
  command: {command: action}
channels:
  observation: [message]
