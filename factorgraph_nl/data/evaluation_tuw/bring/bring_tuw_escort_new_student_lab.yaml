# Evaluation scenario bring_tuw_escort_new_student_lab (bring, tuw-freihaus-eg); see ../README.md.
schema: factorgraph_nl/scenario@1
map: tuw-freihaus-eg
places: ../tuw-freihaus-eg.places.yaml
command: Escort the new student to the computer lab.
robot: {at: women's restroom}
people:
- name: student
  at: lobby
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 150}
seed: 3402
