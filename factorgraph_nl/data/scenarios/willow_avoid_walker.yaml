# Willow: a person walks from the elevators along the north hallway towards the robot and
# on to the conference room; the robot, in the hallway, must keep 2.5 m away.
schema: factorgraph_nl/scenario@1
map: willow
command: "Avoid the person."
robot: {at: north hallway}
people:
  - name: person
    at: elevators
    behavior: {kind: walk_to, goal: conference room, speed: 0.8}
limits: {max_time: 60}
seed: 0
