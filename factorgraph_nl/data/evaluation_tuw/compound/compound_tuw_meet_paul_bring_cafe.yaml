# Evaluation scenario compound_tuw_meet_paul_bring_cafe (compound, tuw-freihaus-eg); see ../README.md.
schema: factorgraph_nl/scenario@1
map: tuw-freihaus-eg
places: ../tuw-freihaus-eg.places.yaml
command: Meet Paul at the copy room and bring him to the café.
robot: {at: robotics lab}
people:
- name: paul
  at: copy room
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 180}
seed: 3502
