# Evaluation scenario meet_nurse_copy_room (meet, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Could you meet the nurse near the copy room?
robot: {at: kitchen}
people:
- name: nurse
  at: lobby
  behavior: {kind: walk_to, goal: copy room, speed: 0.6}
limits: {max_time: 90}
seed: 1205
