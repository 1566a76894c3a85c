# Evaluation scenario compound_follow_nurse_towards_lab (compound, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Follow the nurse to the lounge. Then move towards the robot lab.
robot: {at: cubicles}
people:
- name: nurse
  at: north hallway
  behavior: {kind: walk_to, goal: lounge, speed: 0.8, delay: 2}
limits: {max_time: 150}
seed: 1505
