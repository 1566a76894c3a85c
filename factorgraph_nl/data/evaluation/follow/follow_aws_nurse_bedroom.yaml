# Evaluation scenario follow_aws_nurse_bedroom (follow, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Follow the nurse into the bedroom.
robot: {at: living room}
people:
- name: nurse
  at: living room
  behavior: {kind: walk_to, goal: bedroom, speed: 0.7, delay: 3}
limits: {max_time: 90}
seed: 1106
