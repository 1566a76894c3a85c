# Evaluation scenario go_library (go, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Please drive to the library.
robot: {at: 32-341}
people:
- name: tom
  at: east hallway
  behavior: {kind: wander, speed: 0.6}
limits: {max_time: 60}
seed: 1001
