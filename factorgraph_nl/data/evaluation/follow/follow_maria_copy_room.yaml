# Evaluation scenario follow_maria_copy_room (follow, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Follow Maria into the copy room.
robot: {at: lobby}
people:
- name: maria
  at: kitchen
  behavior: {kind: walk_to, goal: copy room, speed: 0.7, delay: 2}
limits: {max_time: 90}
seed: 1101
