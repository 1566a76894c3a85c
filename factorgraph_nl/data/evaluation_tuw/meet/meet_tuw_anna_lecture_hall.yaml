# Evaluation scenario meet_tuw_anna_lecture_hall (meet, tuw-freihaus-eg); see ../README.md.
schema: factorgraph_nl/scenario@1
map: tuw-freihaus-eg
places: ../tuw-freihaus-eg.places.yaml
command: Could you meet up with Anna in the lecture hall?
robot: {at: men's restroom}
people:
- name: anna
  at: lecture hall
  behavior: {kind: stay}
limits: {max_time: 100}
seed: 3202
