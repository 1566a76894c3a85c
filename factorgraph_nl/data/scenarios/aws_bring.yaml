# AWS small house: the nurse waits in the dining room and walks with the robot once it
# comes within 1.5 m; the robot starts in the kitchen.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: "Bring the nurse to the bedroom."
robot: {at: kitchen}
people:
  - name: nurse
    at: dining room
    behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 150}
seed: 0
