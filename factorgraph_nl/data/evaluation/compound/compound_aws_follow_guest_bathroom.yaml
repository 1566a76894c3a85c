# Evaluation scenario compound_aws_follow_guest_bathroom (compound, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Follow the guest to the living room, then go into the bathroom.
robot: {at: dining room}
people:
- name: guest
  at: bedroom
  behavior: {kind: walk_to, goal: living room, speed: 0.7}
limits: {max_time: 150}
seed: 1507
