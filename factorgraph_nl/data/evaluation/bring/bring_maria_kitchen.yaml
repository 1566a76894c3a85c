# Evaluation scenario bring_maria_kitchen (bring, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Bring Maria to the kitchen.
robot: {at: copy room}
people:
- name: maria
  at: lobby
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 120}
seed: 1401
