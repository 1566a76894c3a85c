# Evaluation scenario bring_nurse_library (bring, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Please bring the nurse to the library.
robot: {at: 32-341}
people:
- name: nurse
  at: east hallway
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 120}
seed: 1402
