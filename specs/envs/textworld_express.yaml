# TextWorldExpress (Jansen and Cote, 2022) behind the process protocol:
# scripts/envs/textworld_express_env.py talks to the package's game engine
# (a JAR run through py4j; Java 17+). `scripts/process-envs.sh install`
# makes the venv; `eval "$(scripts/process-envs.sh env)"` points
# MONOLOGUE_TWX_PYTHON at it. Tasks choose the game with `env_params`.
kind: env
name: textworld_express
backend: process
process:
  command: ["${MONOLOGUE_TWX_PYTHON:-python3}", "../../scripts/envs/textworld_express_env.py"]
  timeout_s: 60
  params: {fold: train, step_limit: 50}
skills:
  command: {command: action}
  done: {}
channels:
  observation: [message]
  look: [message]
  inventory: [message]
