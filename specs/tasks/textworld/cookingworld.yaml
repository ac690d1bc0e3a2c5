# CookingWorld: read the recipe, gather and prepare two ingredients, eat the meal.
kind: task
name: cookingworld
env: ../../envs/textworld_express.yaml
format: ../../formats/textworld_cooking.yaml
feedback: [look, observation]
env_params:
  game: cookingworld
  game_params: "numLocations=1,numIngredients=2,numDistractorItems=2,includeDoors=0,limitInventorySize=0"
instruction: "{{ env_task }}"
goal: "success"
max_steps: 30
