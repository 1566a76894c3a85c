# Evaluation scenario avoid_aws_guest (avoid, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Avoid the guest.
robot: {at: dining room}
people:
- name: guest
  at: bedroom
  behavior: {kind: walk_to, goal: dining room, speed: 0.5}  # comes to the robot's room
limits: {max_time: 60}
seed: 1306
