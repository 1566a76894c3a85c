# Evaluation scenario avoid_steer_clear_doctor (avoid, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Steer clear of the doctor.
robot: {at: elevators}
people:
- name: doctor
  at: conference room
  behavior: {kind: walk_to, goal: elevators, speed: 0.7}
limits: {max_time: 40}
seed: 1304
