# Temporal corpus scenario cond_willow_soon_bob_kitchen (as soon as, willow): Bob walks from the copy room to the lobby; see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: As soon as Bob shows up, take him to the kitchen.
robot: {at: lobby}
people:
- name: bob
  at: copy room
  behavior: {kind: walk_to, goal: lobby, speed: 0.8, delay: 10, when_reached: follow_robot}
limits: {max_time: 220}
seed: 7204
