# Temporal corpus scenario cond_w10_stay_lounge_manager_follow (until, willow-2010): the manager stands 20 s, then walks to the kitchen; see ../README.md.
schema: factorgraph_nl/scenario@1
map: ../../maps/willow-2010/willow-2010.yaml
places: willow-2010.places.yaml
command: Stay in the lounge until the manager starts walking, then follow him.
robot:
  xy: [17.8, 35.6]
people:
- name: manager
  at: [20.6, 36.6]
  behavior: {kind: walk_to, goal: kitchen, speed: 0.8, delay: 20}
limits: {max_time: 220}
seed: 7107
