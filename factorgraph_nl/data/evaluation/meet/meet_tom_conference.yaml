# Evaluation scenario meet_tom_conference (meet, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Go meet Tom at the conference room.
robot: {at: cubicles}
people:
- name: tom
  at: north hallway
  behavior: {kind: walk_to, goal: conference room, speed: 0.6}
limits: {max_time: 90}
seed: 1202
