# Beyond-the-paper scenario bring_escort_sam_bathroom (bring, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: "Escort Sam to the bathroom."
robot: {at: study}
people:
- name: sam
  at: dining room
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 120}
seed: 2003
