# Temporal corpus scenario cond_willow_see_nurse_follow (when, willow): the nurse walks from the library, out of view, past the robot; see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: When you see the nurse, follow her.
robot:
  xy: [36.0, 19.0]
people:
- name: nurse
  at: library
  behavior:
    kind: waypoints
    via: [east hallway, robot lab, seminar room]
    speed: 0.8
    delay: 5
limits: {max_time: 200}
seed: 7202
perception: {range: 10, noise: 0.05, dropout: 0.0}
