# Temporal corpus scenario cond_willow_wait_elevators_tom_lounge (until, willow): Tom walks from the copy room to the elevators; see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Wait at the elevators until Tom arrives, then bring him to the lounge.
robot: {at: cubicles}
people:
- name: tom
  at: copy room
  behavior: {kind: walk_to, goal: elevators, speed: 0.8, delay: 20, when_reached: follow_robot}
limits: {max_time: 240}
seed: 7201
