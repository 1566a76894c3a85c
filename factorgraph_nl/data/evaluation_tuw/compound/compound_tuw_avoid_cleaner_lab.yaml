# Evaluation scenario compound_tuw_avoid_cleaner_lab (compound, tuw-freihaus-eg); see ../README.md.
schema: factorgraph_nl/scenario@1
map: tuw-freihaus-eg
places: ../tuw-freihaus-eg.places.yaml
command: Avoid the cleaner, then go to the computer lab.
robot: {at: elevators}
people:
- name: cleaner
  at: computer lab
  behavior: {kind: walk_to, goal: elevators, speed: 0.6}
limits: {max_time: 150}
seed: 3503
