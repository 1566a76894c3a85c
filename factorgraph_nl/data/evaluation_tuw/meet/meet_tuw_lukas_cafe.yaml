# Evaluation scenario meet_tuw_lukas_cafe (meet, tuw-freihaus-eg); see ../README.md.
schema: factorgraph_nl/scenario@1
map: tuw-freihaus-eg
places: ../tuw-freihaus-eg.places.yaml
command: Go meet Lukas in the café.
robot: {at: robotics lab}
people:
- name: lukas
  at: copy room
  behavior: {kind: walk_to, goal: café, speed: 0.6}
limits: {max_time: 100}
seed: 3203
