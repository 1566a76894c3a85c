# Evaluation scenario follow_doctor_go_after (follow, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Go after the doctor.
robot: {at: east hallway}
people:
- name: doctor
  at: 32-345
  behavior: {kind: walk_to, goal: library, speed: 0.8}
limits: {max_time: 90}
seed: 1102
