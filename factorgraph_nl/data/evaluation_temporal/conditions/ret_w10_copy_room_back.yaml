# Temporal corpus scenario ret_w10_copy_room_back (return, willow-2010): there and back from the lobby; see ../README.md.
schema: factorgraph_nl/scenario@1
map: ../../maps/willow-2010/willow-2010.yaml
places: willow-2010.places.yaml
command: Go to the copy room and then come back.
robot: {at: lobby}
people:
- name: janitor
  at: kitchen
  behavior: {kind: stay}
limits: {max_time: 150}
seed: 7109
