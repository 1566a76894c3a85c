# Beyond-the-paper scenario compound_dining_then_meet_sam_bedroom (compound, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: "Go to the dining room and then meet Sam in the bedroom."
robot: {at: bathroom}
people:
- name: sam
  at: bedroom
  behavior: {kind: stay}
limits: {max_time: 120}
seed: 2006
