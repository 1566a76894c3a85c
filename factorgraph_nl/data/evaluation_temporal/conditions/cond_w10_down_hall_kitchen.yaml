# Temporal corpus scenario cond_w10_down_hall_kitchen (until, willow-2010): from the lobby up the main hallway to the kitchen; see ../README.md.
schema: factorgraph_nl/scenario@1
map: ../../maps/willow-2010/willow-2010.yaml
places: willow-2010.places.yaml
command: Go down the hall until you reach the kitchen.
robot: {at: lobby}
people:
- name: janitor
  at: copy room
  behavior: {kind: stay}
limits: {max_time: 150}
seed: 7102
