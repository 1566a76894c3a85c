# Temporal corpus scenario cond_willow_lounge_see_alice_follow (until, willow): Alice walks from the conference room to the seminar room; see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Wait in the lounge until you see Alice, then follow her.
robot: {at: lounge}
people:
- name: alice
  at: conference room
  behavior: {kind: walk_to, goal: seminar room, speed: 0.8, delay: 5}
limits: {max_time: 220}
seed: 7205
perception: {range: 10, noise: 0.05, dropout: 0.0}
