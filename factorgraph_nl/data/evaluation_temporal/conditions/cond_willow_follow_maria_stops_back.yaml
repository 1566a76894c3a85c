# Temporal corpus scenario cond_willow_follow_maria_stops_back (until, willow): Maria walks from the cubicles to the conference room; see ../README.md.
# Maria sets off after 10 s: with 3 s no robot could follow her (see ../README.md, "Changed for fairness").
schema: factorgraph_nl/scenario@1
map: willow
command: Follow Maria until she stops, then come back.
robot: {at: lounge}
people:
- name: maria
  at: cubicles
  behavior: {kind: walk_to, goal: conference room, speed: 0.7, delay: 10}
limits: {max_time: 200}
seed: 7203
