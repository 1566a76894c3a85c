# Evaluation scenario avoid_aws_man (avoid, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Avoid the man.
robot: {at: bathroom}
people:
- name: man
  at: dining room
  behavior: {kind: walk_to, goal: bathroom, speed: 0.6}
limits: {max_time: 40}
seed: 1308
