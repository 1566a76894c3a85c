# Evaluation scenario avoid_maria_copy_room (avoid, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Avoid Maria on your way to the copy room.
robot: {at: lobby}
people:
- name: maria
  at: central hallway  # on the robot's way, and going where it goes
  behavior: {kind: walk_to, goal: copy room, speed: 0.6}
limits: {max_time: 60}
seed: 1305
