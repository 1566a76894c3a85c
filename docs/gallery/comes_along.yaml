schema: factorgraph_nl/scenario@1
map: aws-small-house
command: "Bring the nurse to the bedroom."
robot: {at: kitchen}
people:
  - name: nurse
    at: dining room
    behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 60}
seed: 0
