# Temporal corpus scenario cond_willow_kitchen_wait_ben (until, willow): Ben sets off from the lobby for the kitchen after 45 s; see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Go to the kitchen and wait until Ben arrives.
robot: {at: lounge}
people:
- name: ben
  at: lobby
  behavior: {kind: walk_to, goal: kitchen, speed: 0.7, delay: 45}
limits: {max_time: 200}
seed: 7208
