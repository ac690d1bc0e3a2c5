# gymnasium's FrozenLake as a text env (scripts/envs/gym_frozen_lake_env.py).
kind: env
name: frozen_lake
backend: process
process:
  command: ["${MONOLOGUE_GYM_PYTHON:-python3}", "../../../scripts/envs/gym_frozen_lake_env.py"]
  timeout_s: 20
  params: {map_name: 4x4, is_slippery: false}
skills:
  command: {command: action}
  done: {}
channels:
  observation: [message]
