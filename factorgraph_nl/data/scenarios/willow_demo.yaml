# `fgnl demo`: a compound command with a moving person. The robot starts in the lobby; a
# person in the kitchen waits 15 s, then walks to the lounge across the building.
schema: factorgraph_nl/scenario@1
map: willow
command: "Go to the kitchen, then follow the person to the lounge."
robot: {at: lobby}
people:
  - name: person
    at: kitchen
    behavior: {kind: walk_to, goal: lounge, speed: 0.8, delay: 15}
limits: {max_time: 150}
seed: 0
