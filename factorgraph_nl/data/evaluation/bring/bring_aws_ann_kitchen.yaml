# Evaluation scenario bring_aws_ann_kitchen (bring, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Bring Ann to the kitchen.
robot: {at: dining room}
people:
- name: ann
  at: living room
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 120}
seed: 1406
