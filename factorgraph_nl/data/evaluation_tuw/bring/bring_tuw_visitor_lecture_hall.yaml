# Evaluation scenario bring_tuw_visitor_lecture_hall (bring, tuw-freihaus-eg); see ../README.md.
schema: factorgraph_nl/scenario@1
map: tuw-freihaus-eg
places: ../tuw-freihaus-eg.places.yaml
command: Bring the visitor to the lecture hall.
robot: {at: elevators}
people:
- name: visitor
  at: lobby
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 160}
seed: 3401
