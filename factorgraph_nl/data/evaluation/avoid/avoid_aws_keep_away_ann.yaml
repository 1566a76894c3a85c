# Evaluation scenario avoid_aws_keep_away_ann (avoid, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Keep away from Ann.
robot: {at: living room}
people:
- name: ann
  at: bedroom
  behavior: {kind: walk_to, goal: living room, speed: 0.6}
limits: {max_time: 40}
seed: 1307
