# A person stands a few metres from the robot in the central hallway (tutorial_teach_verb.md).
schema: factorgraph_nl/scenario@1
map: willow
command: "Retreat from the person."
robot: {xy: [32.1, 27.0]}
people:
  - name: person
    at: [32.1, 29.5]
    behavior: {kind: stay}
limits: {max_time: 60, dt: 0.1}
seed: 0
