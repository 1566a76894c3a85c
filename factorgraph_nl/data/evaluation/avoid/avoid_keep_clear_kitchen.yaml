# Evaluation scenario avoid_keep_clear_kitchen (avoid, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Keep clear of the visitor while you go to the kitchen.
robot: {at: lobby}
people:
- name: visitor
  at: kitchen
  behavior: {kind: walk_to, goal: copy room, speed: 0.7}
limits: {max_time: 60}
seed: 1300
