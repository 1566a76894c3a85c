# Evaluation scenario avoid_tuw_jonas_cafe (avoid, tuw-freihaus-eg); see ../README.md.
schema: factorgraph_nl/scenario@1
map: tuw-freihaus-eg
places: ../tuw-freihaus-eg.places.yaml
command: Avoid Jonas on the way to the café.
robot: {at: robotics lab}
people:
- name: jonas
  at: café
  behavior: {kind: walk_to, goal: robotics lab, speed: 0.6}
limits: {max_time: 110}
seed: 3303
