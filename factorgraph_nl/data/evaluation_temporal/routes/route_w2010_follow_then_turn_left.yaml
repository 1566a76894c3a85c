# Evaluation scenario route_w2010_follow_then_turn_left (follow + route, willow-2010); see ../README.md.
# The man walks east along the north corridor and stops short of the north room's branch;
# the robot follows him, then turns left into the branch.
schema: factorgraph_nl/scenario@1
map: willow-2010
places: willow-2010.places.yaml
command: Follow the man, then turn left.
robot: {xy: [19.0, 55.0]}
people:
- name: man
  at: [21.5, 54.0]
  behavior: {kind: waypoints, via: [[28.3, 52.5]], speed: 0.7}
limits: {max_time: 120}
seed: 2115
