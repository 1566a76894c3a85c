# Temporal corpus scenario cond_w10_meet_paul_before_leaves (before, willow-2010): Paul leaves the kitchen after 45 s; see ../README.md.
schema: factorgraph_nl/scenario@1
map: ../../maps/willow-2010/willow-2010.yaml
places: willow-2010.places.yaml
command: Meet Paul in the kitchen before he leaves.
robot: {at: hallway}
people:
- name: paul
  at: kitchen
  behavior: {kind: walk_to, goal: north hallway, speed: 0.8, delay: 45}
limits: {max_time: 150}
seed: 7110
