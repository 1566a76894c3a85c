# Beyond-the-paper scenario avoid_stay_away_from_sam (avoid, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: "Stay away from Sam."
robot: {at: living room}
people:
- name: sam
  at: kitchen
  behavior: {kind: approach_robot, speed: 0.5}
limits: {max_time: 120}
seed: 2002
