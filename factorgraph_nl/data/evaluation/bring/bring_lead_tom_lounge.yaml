# Evaluation scenario bring_lead_tom_lounge (bring, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Lead Tom to the lounge.
robot: {at: lounge}
people:
- name: tom
  at: cubicles
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 120}
seed: 1404
