# Beyond-the-paper scenario bring_take_kim_copy_room (bring, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: "Please take Kim to the copy room."
robot: {at: lounge}
people:
- name: kim
  at: kitchen
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 120}
seed: 2004
