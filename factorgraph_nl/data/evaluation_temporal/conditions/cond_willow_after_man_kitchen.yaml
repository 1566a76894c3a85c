# Temporal corpus scenario cond_willow_after_man_kitchen (after, willow): the man leaves for the copy room after 15 s; see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: After the man leaves the kitchen, go to the kitchen.
robot: {at: lobby}
people:
- name: man
  at: kitchen
  behavior: {kind: walk_to, goal: copy room, speed: 0.7, delay: 15}
limits: {max_time: 120}
seed: 7206
