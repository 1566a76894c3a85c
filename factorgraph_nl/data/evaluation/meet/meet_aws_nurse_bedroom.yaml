# Evaluation scenario meet_aws_nurse_bedroom (meet, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Meet the nurse at the bedroom.
robot: {at: living room}
people:
- name: nurse
  at: study
  behavior: {kind: walk_to, goal: bedroom, speed: 0.6}
limits: {max_time: 90}
seed: 1209
