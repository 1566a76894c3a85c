# The default scenario (the robot waits in the north hallway while a person walks from the
# elevators to the kitchen) with 20 bystanders wandering the floor, whom the command never
# names: the robot must follow the person without touching anyone.
schema: factorgraph_nl/scenario@1
map: willow
command: "Follow the person to the kitchen."
robot: {at: north hallway}
people:
  - name: person
    at: elevators
    behavior: {kind: walk_to, goal: kitchen, speed: 0.8, delay: 0}
  - name: ada
    at: kitchen
    behavior: {kind: wander, speed: 0.8}
  - name: ben
    at: lobby
    behavior: {kind: wander, speed: 0.8}
  - name: cal
    at: conference room
    behavior: {kind: wander, speed: 0.8}
  - name: dee
    at: "men's restroom"
    behavior: {kind: wander, speed: 0.8}
  - name: eli
    at: "women's restroom"
    behavior: {kind: wander, speed: 0.8}
  - name: fay
    at: west hallway
    behavior: {kind: wander, speed: 0.8}
  - name: gus
    at: central hallway
    behavior: {kind: wander, speed: 0.8}
  - name: hal
    at: east hallway
    behavior: {kind: wander, speed: 0.8}
  - name: ivy
    at: lounge
    behavior: {kind: wander, speed: 0.8}
  - name: jon
    at: cubicles
    behavior: {kind: wander, speed: 0.8}
  - name: kai
    at: robot lab
    behavior: {kind: wander, speed: 0.8}
  - name: lea
    at: copy room
    behavior: {kind: wander, speed: 0.8}
  - name: max
    at: library
    behavior: {kind: wander, speed: 0.8}
  - name: nia
    at: seminar room
    behavior: {kind: wander, speed: 0.8}
  - name: oto
    at: "32-331"
    behavior: {kind: wander, speed: 0.8}
  - name: pam
    at: "32-333"
    behavior: {kind: wander, speed: 0.8}
  - name: quinn
    at: "32-335"
    behavior: {kind: wander, speed: 0.8}
  - name: rae
    at: "32-330"
    behavior: {kind: wander, speed: 0.8}
  - name: sam
    at: "32-332"
    behavior: {kind: wander, speed: 0.8}
  - name: tia
    at: "32-341"
    behavior: {kind: wander, speed: 0.8}
limits: {max_time: 240, dt: 0.1}
seed: 0
