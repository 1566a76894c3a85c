# Temporal corpus scenario ret_willow_copy_room_return (return, willow): there and back from the kitchen; see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Go to the copy room and then return.
robot: {at: kitchen}
people:
- name: visitor
  at: lounge
  behavior: {kind: stay}
limits: {max_time: 150}
seed: 7210
