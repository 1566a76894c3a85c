# Evaluation scenario meet_aws_me_kitchen (meet, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Come meet me in the kitchen.
robot: {at: bathroom}
people:
- name: carl
  at: bedroom
  behavior: {kind: walk_to, goal: kitchen, speed: 0.7}
  speaker: true
limits: {max_time: 90}
seed: 1208
