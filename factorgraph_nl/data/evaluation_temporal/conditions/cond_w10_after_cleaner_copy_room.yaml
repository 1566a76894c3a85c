# Temporal corpus scenario cond_w10_after_cleaner_copy_room (after, willow-2010): the cleaner leaves for the lounge after 20 s; see ../README.md.
schema: factorgraph_nl/scenario@1
map: ../../maps/willow-2010/willow-2010.yaml
places: willow-2010.places.yaml
command: After the cleaner leaves the copy room, go to the copy room.
robot: {at: atrium}
people:
- name: cleaner
  at: copy room
  behavior: {kind: walk_to, goal: lounge, speed: 0.7, delay: 20}
limits: {max_time: 150}
seed: 7106
