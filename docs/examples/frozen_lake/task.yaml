kind: task
name: frozen_lake
env: env.yaml
format: format.yaml
feedback: [observation]
instruction: "{{ env_task }}"
goal: "success"
max_steps: 20
