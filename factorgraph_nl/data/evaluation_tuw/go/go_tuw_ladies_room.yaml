# Evaluation scenario go_tuw_ladies_room (go, tuw-freihaus-eg); see ../README.md.
schema: factorgraph_nl/scenario@1
map: tuw-freihaus-eg
places: ../tuw-freihaus-eg.places.yaml
command: Could you go to the ladies' room?
robot: {at: office 1.23}
people:
- name: tutor
  at: computer lab
  behavior: {kind: wander, speed: 0.6}
limits: {max_time: 100}
seed: 3002
