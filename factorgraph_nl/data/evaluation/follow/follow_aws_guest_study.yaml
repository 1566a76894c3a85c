# Evaluation scenario follow_aws_guest_study (follow, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Trail the guest to the study.
robot: {at: living room}
people:
- name: guest
  at: dining room
  behavior: {kind: walk_to, goal: study, speed: 0.7}
limits: {max_time: 90}
seed: 1108
