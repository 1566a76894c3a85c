# Evaluation scenario go_tuw_computer_lab (go, tuw-freihaus-eg); see ../README.md.
schema: factorgraph_nl/scenario@1
map: tuw-freihaus-eg
places: ../tuw-freihaus-eg.places.yaml
command: Head over to the computer lab, please.
robot: {at: lobby}
people:
- name: student
  at: elevators
  behavior: {kind: walk_to, goal: men's restroom, speed: 0.7}
limits: {max_time: 90}
seed: 3001
