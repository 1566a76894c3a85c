# Beyond-the-paper scenario avoid_kim_while_going_lounge (avoid, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: "Avoid Kim while going to the lounge."
robot: {at: lobby}
people:
- name: kim
  at: lounge
  behavior: {kind: walk_to, goal: lobby, speed: 0.7}
limits: {max_time: 120}
seed: 2001
