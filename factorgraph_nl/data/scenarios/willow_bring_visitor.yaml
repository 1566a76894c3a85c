# A visitor waits at the elevators and walks with the robot once it comes within 1.5 m
# (when_reached: follow_robot), so the robot can bring them to the conference room.
schema: factorgraph_nl/scenario@1
map: willow
command: "Bring the visitor to the conference room."
robot: {at: cubicles}
people:
  - name: visitor
    at: elevators
    behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 240}
seed: 0
