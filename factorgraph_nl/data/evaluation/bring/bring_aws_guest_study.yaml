# Evaluation scenario bring_aws_guest_study (bring, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Bring the guest into the study.
robot: {at: living room}
people:
- name: guest
  at: bedroom
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 120}
seed: 1408
