# Temporal corpus scenario cond_willow_when_sam_copy_room_lobby (when, willow): Sam walks down the east hallway to the copy room; see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: When Sam reaches the copy room, go to the lobby.
robot: {at: kitchen}
people:
- name: sam
  at: east hallway
  behavior: {kind: walk_to, goal: copy room, speed: 0.7, delay: 5}
limits: {max_time: 150}
seed: 7207
