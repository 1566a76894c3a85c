# AWS small house: Ann (the speaker) walks from the bedroom to the living room; the
# robot starts in the kitchen.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: "Meet me in the living room."
robot: {at: kitchen}
people:
  - name: ann
    speaker: true
    at: bedroom
    behavior: {kind: walk_to, goal: living room, speed: 0.7, delay: 0}
limits: {max_time: 120}
seed: 0
