# The README's headline command. Tom walks from the cubicles to the elevators; once the
# robot has come within 1.5 m of him he walks with it (when_reached: follow_robot), which is
# how a person in a scenario "is taken" somewhere: without it Tom would stay at the
# elevators and no robot could bring him to the lounge.
schema: factorgraph_nl/scenario@1
map: willow
command: "Meet Tom at the elevators, then take him to the lounge."
robot: {at: kitchen}
people:
  - name: tom
    at: cubicles
    behavior: {kind: walk_to, goal: elevators, speed: 0.8, delay: 0, when_reached: follow_robot}
limits: {max_time: 240}
seed: 0
