# Evaluation scenario compound_avoid_man_seminar (compound, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Avoid the man and go to the seminar room.
robot: {at: lounge}
people:
- name: man
  at: seminar room  # on the robot's way, walking towards it
  behavior: {kind: walk_to, goal: lounge, speed: 0.6}
limits: {max_time: 150}
seed: 1504
