# Evaluation scenario follow_visitor (follow, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Please follow the visitor.
robot: {at: north hallway}
people:
- name: visitor
  at: elevators
  behavior: {kind: walk_to, goal: conference room, speed: 0.7}
limits: {max_time: 90}
seed: 1103
