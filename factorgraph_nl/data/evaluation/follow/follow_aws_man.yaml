# Evaluation scenario follow_aws_man (follow, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Follow the man.
robot: {at: bedroom}
people:
- name: man
  xy: [-2.5, -1.27]  # 2 m ahead on his route, not on the robot (starts >= 1 m apart)
  behavior: {kind: walk_to, goal: kitchen, speed: 0.8, delay: 3}
limits: {max_time: 90}
seed: 1109
