# Evaluation scenario bring_escort_visitor_elevators (bring, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Escort the visitor to the elevators.
robot: {at: north hallway}
people:
- name: visitor
  at: conference room
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 120}
seed: 1403
