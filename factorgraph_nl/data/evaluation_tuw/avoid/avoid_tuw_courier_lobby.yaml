# Evaluation scenario avoid_tuw_courier_lobby (avoid, tuw-freihaus-eg); see ../README.md.
schema: factorgraph_nl/scenario@1
map: tuw-freihaus-eg
places: ../tuw-freihaus-eg.places.yaml
command: Avoid the courier.
robot: {at: lobby}
people:
- name: courier
  xy: [-40.0, 11.0]
  behavior: {kind: approach_robot, speed: 0.6}
limits: {max_time: 45}
seed: 3302
