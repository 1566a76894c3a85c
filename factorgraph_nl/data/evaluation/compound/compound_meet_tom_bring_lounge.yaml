# Evaluation scenario compound_meet_tom_bring_lounge (compound, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Meet Tom in the cubicles and bring him to the lounge.
robot: {at: north hallway}
people:
- name: tom
  at: cubicles
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 150}
seed: 1502
