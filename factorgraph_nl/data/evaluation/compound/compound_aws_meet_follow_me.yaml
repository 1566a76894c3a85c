# Evaluation scenario compound_aws_meet_follow_me (compound, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Meet me in the living room, then follow me to the kitchen.
robot: {at: bedroom}
people:
- name: dana
  at: study
  behavior:
    kind: waypoints
    via:
    - living room
    - [8.0, 2.0]
    speed: 0.6
  speaker: true
limits: {max_time: 150}
seed: 1509
