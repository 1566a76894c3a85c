# Evaluation scenario avoid_nurse (avoid, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Avoid the nurse.
robot: {at: cubicles}
people:
- name: nurse
  at: elevators
  behavior: {kind: approach_robot, speed: 0.6}
limits: {max_time: 40}
seed: 1301
