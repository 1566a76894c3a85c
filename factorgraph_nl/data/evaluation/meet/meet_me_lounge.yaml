# Evaluation scenario meet_me_lounge (meet, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Meet me in the lounge.
robot: {at: seminar room}
people:
- name: bob
  at: cubicles
  behavior: {kind: walk_to, goal: lounge, speed: 0.7}
  speaker: true
limits: {max_time: 90}
seed: 1203
