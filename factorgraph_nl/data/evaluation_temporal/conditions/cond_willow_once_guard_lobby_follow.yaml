# Temporal corpus scenario cond_willow_once_guard_lobby_follow (once, willow): the guard stands 15 s in the lobby, then walks to the robot lab; see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Once the guard leaves the lobby, follow him.
robot: {at: kitchen}
people:
- name: guard
  at: lobby
  behavior: {kind: walk_to, goal: robot lab, speed: 0.8, delay: 15}
limits: {max_time: 200}
seed: 7209
