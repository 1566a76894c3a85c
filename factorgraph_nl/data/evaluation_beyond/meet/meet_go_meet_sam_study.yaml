# Beyond-the-paper scenario meet_go_meet_sam_study (meet, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: "Go meet Sam in the study."
robot: {at: kitchen}
people:
- name: sam
  at: study
  behavior: {kind: stay}
limits: {max_time: 120}
seed: 2017
