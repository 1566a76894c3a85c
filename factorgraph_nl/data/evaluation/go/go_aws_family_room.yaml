# Evaluation scenario go_aws_family_room (go, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Head to the family room.
robot: {at: bathroom}
people:
- name: guest
  at: dining room
  behavior: {kind: wander, speed: 0.5}
limits: {max_time: 60}
seed: 1009
