# Beyond-the-paper scenario follow_sam_into_kitchen (follow, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: "Follow Sam into the kitchen."
robot: {at: bedroom}
people:
- name: sam
  at: living room
  behavior: {kind: walk_to, goal: kitchen, speed: 0.7, delay: 7}  # waits 7 s: a straight or leading robot gets ahead of him
limits: {max_time: 120}
seed: 2008
