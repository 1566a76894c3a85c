# The speaker ("me") walks from the lounge to the elevators; a wandering nurse is about.
schema: factorgraph_nl/scenario@1
map: willow
command: "Meet me at the elevators."
robot: {at: kitchen}
people:
  - name: bob
    speaker: true
    at: lounge
    behavior: {kind: walk_to, goal: elevators, speed: 0.8, delay: 5}
  - name: nurse
    at: cubicles
    behavior: {kind: wander, speed: 0.6}
limits: {max_time: 240}
seed: 1
