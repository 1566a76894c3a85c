# Evaluation scenario compound_follow_visitor_then_elevators (compound, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Follow the visitor to the conference room. Then go to the elevators.
robot: {at: cubicles}
people:
- name: visitor
  at: north hallway
  behavior: {kind: walk_to, goal: conference room, speed: 0.7, delay: 2}
limits: {max_time: 150}
seed: 1501
