# Evaluation scenario avoid_aws_try_bob (avoid, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Try to avoid Bob.
robot: {at: dining room}
people:
- name: bob
  at: kitchen
  behavior: {kind: walk_to, goal: study, speed: 0.6}
limits: {max_time: 40}
seed: 1309
