# Evaluation scenario meet_visitor_lobby (meet, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Meet the visitor in the lobby.
robot: {at: copy room}
people:
- name: visitor
  at: kitchen
  behavior: {kind: walk_to, goal: lobby, speed: 0.6}
limits: {max_time: 90}
seed: 1201
