# The scenario `fgnl run COMMAND` uses without --scenario (factorgraph_nl.sim.default_scenario):
# the robot waits in the north hallway while a person walks from the elevators to the kitchen.
schema: factorgraph_nl/scenario@1
map: willow
command: "Follow the person to the kitchen."
robot: {at: north hallway}
people:
  - name: person
    at: elevators
    behavior: {kind: walk_to, goal: kitchen, speed: 0.8, delay: 0}
limits: {max_time: 240, dt: 0.1}
seed: 0
