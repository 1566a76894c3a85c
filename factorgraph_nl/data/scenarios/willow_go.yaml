# Willow: the robot goes from the cubicles to the conference room while a person walks
# along the north hallway.
schema: factorgraph_nl/scenario@1
map: willow
command: "Go to the conference room."
robot: {at: cubicles}
people:
  - name: person
    at: elevators
    behavior: {kind: walk_to, goal: lounge, speed: 0.8}
limits: {max_time: 90}
seed: 0
