# Evaluation scenario compound_aws_bring_nurse_study (compound, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Bring the nurse to the dining room and then go to the study.
robot: {at: bathroom}
people:
- name: nurse
  at: kitchen
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 150}
seed: 1508
