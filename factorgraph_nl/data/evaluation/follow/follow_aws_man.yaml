# Evaluation scenario follow_aws_man (follow, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Follow the man.
robot: {at: bedroom}
people:
- name: man
  at: bedroom
  behavior: {kind: walk_to, goal: kitchen, speed: 0.8, delay: 3}
limits: {max_time: 90}
seed: 1109
