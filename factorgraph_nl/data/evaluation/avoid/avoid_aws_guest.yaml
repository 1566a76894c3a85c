# Evaluation scenario avoid_aws_guest (avoid, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Avoid the guest.
robot: {at: dining room}
people:
- name: guest
  at: bedroom
  behavior: {kind: walk_to, goal: bathroom, speed: 0.5}
limits: {max_time: 40}
seed: 1306
