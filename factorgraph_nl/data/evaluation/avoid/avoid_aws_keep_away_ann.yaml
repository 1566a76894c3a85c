# Evaluation scenario avoid_aws_keep_away_ann (avoid, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Keep away from Ann.
robot:
  xy: [8.0, 2.0]
people:
- name: ann
  at: bedroom
  behavior: {kind: walk_to, goal: kitchen, speed: 0.6}
limits: {max_time: 40}
seed: 1307
