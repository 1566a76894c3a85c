# Evaluation scenario follow_aws_nurse_bedroom (follow, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Follow the nurse into the bedroom.
robot: {at: living room}
people:
- name: nurse
  xy: [1.75, -4.01]  # 2 m ahead on her route, not on the robot
  behavior: {kind: walk_to, goal: bedroom, speed: 0.7, delay: 3}
limits: {max_time: 90}
seed: 1106
