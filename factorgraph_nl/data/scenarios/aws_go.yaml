# AWS small house: the robot crosses the house from the bedroom to the kitchen.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: "Go to the kitchen."
robot: {at: bedroom}
people:
  - name: person
    at: dining room
    behavior: {kind: stay}
limits: {max_time: 90}
seed: 0
