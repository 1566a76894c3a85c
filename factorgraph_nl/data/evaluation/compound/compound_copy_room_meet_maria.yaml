# Evaluation scenario compound_copy_room_meet_maria (compound, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Go to the copy room, then meet Maria in the kitchen.
robot: {at: lobby}
people:
- name: maria
  at: kitchen
  behavior: {kind: stay}
limits: {max_time: 150}
seed: 1503
