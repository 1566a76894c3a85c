# Beyond-the-paper scenario follow_kim_elevators (follow, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: "Follow Kim to the elevators."
robot: {at: kitchen}
people:
- name: kim
  at: lobby
  behavior: {kind: walk_to, goal: elevators, speed: 0.8, delay: 2}
limits: {max_time: 120}
seed: 2007
