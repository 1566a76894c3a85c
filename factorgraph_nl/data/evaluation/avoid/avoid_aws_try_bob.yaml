# Evaluation scenario avoid_aws_try_bob (avoid, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Try to avoid Bob.
robot: {at: dining room}
people:
- name: bob
  at: kitchen
  behavior: {kind: walk_to, goal: dining room, speed: 0.6}  # comes to the robot's room
limits: {max_time: 60}
seed: 1309
