# Evaluation scenario route_avoid_man_second_door_right (avoid + route, willow); see ../README.md.
# The man walks up the east hallway ahead of the robot into the copy room (the first door on
# the right); the robot keeps clear of him and takes the second door (office 32-345).
schema: factorgraph_nl/scenario@1
map: willow
command: Avoid the man and take the second door on your right.
robot: {xy: [44.5, 7.0]}
people:
- name: man
  at: [44.3, 10.2]
  behavior: {kind: walk_to, goal: copy room, speed: 0.6}
limits: {max_time: 90}
seed: 2107
