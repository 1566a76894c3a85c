# Evaluation scenario bring_aws_man_dining (bring, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Could you bring the man to the dining room?
robot: {at: kitchen}
people:
- name: man
  at: study
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 120}
seed: 1409
