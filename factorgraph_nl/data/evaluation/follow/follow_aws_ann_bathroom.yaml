# Evaluation scenario follow_aws_ann_bathroom (follow, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Can you follow Ann to the bathroom?
robot: {at: dining room}
people:
- name: ann
  at: kitchen
  behavior: {kind: walk_to, goal: bathroom, speed: 0.6, delay: 5}  # waits 5 s: a straight or leading robot gets ahead of her
limits: {max_time: 90}
seed: 1107
