# Evaluation scenario meet_doctor (meet, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Please meet the doctor.
robot: {at: 32-341}
people:
- name: doctor
  at: library
  behavior: {kind: stay}
limits: {max_time: 90}
seed: 1204
