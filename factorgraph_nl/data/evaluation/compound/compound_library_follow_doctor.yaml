# Evaluation scenario compound_library_follow_doctor (compound, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Head to the library, then follow the doctor to the east hallway.
robot: {at: 32-343}
people:
- name: doctor
  at: library
  behavior: {kind: walk_to, goal: east hallway, speed: 0.7, delay: 25}
limits: {max_time: 150}
seed: 1500
