# AWS small house: a person walks from the study to the kitchen; the robot waits in the
# dining room.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: "Follow the person to the kitchen."
robot: {at: dining room}
people:
  - name: person
    at: study
    behavior: {kind: walk_to, goal: kitchen, speed: 0.7, delay: 2}
limits: {max_time: 120}
seed: 0
