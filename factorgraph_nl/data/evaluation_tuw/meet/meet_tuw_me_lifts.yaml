# Evaluation scenario meet_tuw_me_lifts (meet, tuw-freihaus-eg); see ../README.md.
schema: factorgraph_nl/scenario@1
map: tuw-freihaus-eg
places: ../tuw-freihaus-eg.places.yaml
command: Please meet me at the lifts.
robot: {at: office 1.23}
people:
- name: eva
  speaker: true
  at: women's restroom
  behavior: {kind: walk_to, goal: elevators, speed: 0.7}
limits: {max_time: 100}
seed: 3201
