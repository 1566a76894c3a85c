# AWS small house: a person walks from the study through the living room to the kitchen,
# past the robot standing in the living room.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: "Avoid the person."
robot: {at: living room}
people:
  - name: person
    at: study
    behavior: {kind: walk_to, goal: kitchen, speed: 0.8, delay: 0}
limits: {max_time: 60}
seed: 0
