# Evaluation scenario meet_aws_ann_dining (meet, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Meet Ann in the dining room.
robot: {at: kitchen}
people:
- name: ann
  at: bedroom
  behavior: {kind: walk_to, goal: dining room, speed: 0.6}
limits: {max_time: 90}
seed: 1206
