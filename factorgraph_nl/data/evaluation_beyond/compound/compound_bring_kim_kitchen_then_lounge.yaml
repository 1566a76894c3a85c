# Beyond-the-paper scenario compound_bring_kim_kitchen_then_lounge (compound, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: "Bring Kim to the kitchen, then go to the lounge."
robot: {at: elevators}
people:
- name: kim
  at: cubicles
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 120}
seed: 2005
