# Evaluation scenario follow_nurse_lounge (follow, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Could you trail the nurse to the lounge?
robot: {at: north hallway}
people:
- name: nurse
  at: cubicles
  behavior: {kind: walk_to, goal: lounge, speed: 0.8}
limits: {max_time: 90}
seed: 1100
