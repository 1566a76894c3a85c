# Temporal corpus scenario cond_w10_see_nurse_follow (when, willow-2010): the nurse walks from the kitchen, out of view, to the atrium; see ../README.md.
schema: factorgraph_nl/scenario@1
map: ../../maps/willow-2010/willow-2010.yaml
places: willow-2010.places.yaml
command: When you see the nurse, follow her.
robot: {at: conference room}
people:
- name: nurse
  at: kitchen
  behavior: {kind: walk_to, goal: atrium, speed: 0.8, delay: 5}
limits: {max_time: 200}
seed: 7104
perception: {range: 10, noise: 0.05, dropout: 0.0}
