# Beyond-the-paper scenario meet_kim_at_kitchen (meet, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: "Meet Kim at the kitchen."
robot: {at: cubicles}
people:
- name: kim
  at: kitchen
  behavior: {kind: stay}
limits: {max_time: 120}
seed: 2018
