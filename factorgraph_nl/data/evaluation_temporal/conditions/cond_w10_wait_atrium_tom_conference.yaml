# Temporal corpus scenario cond_w10_wait_atrium_tom_conference (until, willow-2010): Tom walks from the lounge to the atrium after 15 s; see ../README.md.
schema: factorgraph_nl/scenario@1
map: ../../maps/willow-2010/willow-2010.yaml
places: willow-2010.places.yaml
command: Wait in the atrium until Tom arrives, then take him to the conference room.
robot: {at: atrium}
people:
- name: tom
  at: lounge
  behavior: {kind: walk_to, goal: atrium, speed: 0.8, delay: 15, when_reached: follow_robot}
limits: {max_time: 180}
seed: 7101
