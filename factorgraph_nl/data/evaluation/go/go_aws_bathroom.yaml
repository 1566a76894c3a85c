# Evaluation scenario go_aws_bathroom (go, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Walk over to the bathroom.
robot: {at: kitchen}
people:
- name: ann
  at: living room
  behavior: {kind: stay}
limits: {max_time: 60}
seed: 1006
