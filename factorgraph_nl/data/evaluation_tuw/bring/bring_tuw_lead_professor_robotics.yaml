# Evaluation scenario bring_tuw_lead_professor_robotics (bring, tuw-freihaus-eg); see ../README.md.
schema: factorgraph_nl/scenario@1
map: tuw-freihaus-eg
places: ../tuw-freihaus-eg.places.yaml
command: Lead the professor to the robotics lab.
robot: {at: copy room}
people:
- name: professor
  at: café
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 150}
seed: 3403
