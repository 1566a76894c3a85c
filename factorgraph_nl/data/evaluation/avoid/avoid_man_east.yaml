# Evaluation scenario avoid_man_east (avoid, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Please avoid the man.
robot: {at: east hallway}
people:
- name: man
  at: library
  behavior: {kind: approach_robot, speed: 0.6}
limits: {max_time: 40}
seed: 1303
