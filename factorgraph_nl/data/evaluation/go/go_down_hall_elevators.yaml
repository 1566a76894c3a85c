# Evaluation scenario go_down_hall_elevators (go, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Go down the hall to the elevators.
robot: {at: conference room}
people:
- name: nurse
  at: cubicles
  behavior: {kind: walk_to, goal: lounge, speed: 0.7}
limits: {max_time: 60}
seed: 1004
