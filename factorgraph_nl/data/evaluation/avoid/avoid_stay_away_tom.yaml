# Evaluation scenario avoid_stay_away_tom (avoid, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Stay away from Tom.
robot: {at: lounge}
people:
- name: tom
  at: cubicles
  behavior: {kind: walk_to, goal: lounge, speed: 0.7}
limits: {max_time: 90}  # long enough for Tom to reach the lounge
seed: 1302
