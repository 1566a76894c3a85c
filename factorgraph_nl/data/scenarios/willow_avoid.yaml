# A person walks up to the robot in the north hallway; the robot must keep 2.5 m away.
schema: factorgraph_nl/scenario@1
map: willow
command: "Avoid the person."
robot: {at: north hallway}
people:
  - name: person
    at: elevators
    behavior: {kind: approach_robot, speed: 0.8}
limits: {max_time: 120}
seed: 0
