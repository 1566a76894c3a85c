# Evaluation scenario meet_aws_guest (meet, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Meet the guest.
robot: {at: kitchen}
people:
- name: guest
  at: study
  behavior: {kind: stay}
limits: {max_time: 90}
seed: 1207
