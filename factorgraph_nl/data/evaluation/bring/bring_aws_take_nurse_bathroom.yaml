# Evaluation scenario bring_aws_take_nurse_bathroom (bring, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Take the nurse to the bathroom.
robot: {at: living room}
people:
- name: nurse
  at: kitchen
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 120}
seed: 1407
