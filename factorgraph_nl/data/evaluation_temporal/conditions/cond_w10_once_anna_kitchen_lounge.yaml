# Temporal corpus scenario cond_w10_once_anna_kitchen_lounge (once, willow-2010): Anna walks from the lobby to the kitchen; see ../README.md.
schema: factorgraph_nl/scenario@1
map: ../../maps/willow-2010/willow-2010.yaml
places: willow-2010.places.yaml
command: Once Anna gets to the kitchen, go to the lounge.
robot: {at: atrium}
people:
- name: anna
  at: lobby
  behavior: {kind: walk_to, goal: kitchen, speed: 0.8, delay: 2}
limits: {max_time: 200}
seed: 7105
