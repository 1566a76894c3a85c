# Evaluation scenario compound_aws_kitchen_meet_ann (compound, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Go to the kitchen, then meet Ann in the dining room.
robot: {at: bathroom}
people:
- name: ann
  at: bedroom
  behavior: {kind: walk_to, goal: dining room, speed: 0.5, delay: 10}
limits: {max_time: 150}
seed: 1506
