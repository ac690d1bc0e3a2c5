# TextWorld Commonsense (TWC): tidy up one room, two items to put away.
kind: task
name: twc
env: ../../envs/textworld_express.yaml
format: ../../formats/textworld.yaml
feedback: [look, observation]
env_params:
  game: twc
  game_params: "numLocations=1,numItemsToPutAway=2,includeDoors=0,limitInventorySize=0"
instruction: "{{ env_task }}"
goal: "success"
max_steps: 20
