# Evaluation scenario route_w2010_first_door_right (route, willow-2010); see ../README.md.
# In the north corridor, the way on runs east: the first opening on the right leads south
# into the open area below the corridor.
schema: factorgraph_nl/scenario@1
map: willow-2010
places: willow-2010.places.yaml
command: Take the first door on your right.
robot: {xy: [30.0, 53.5]}
people: []
limits: {max_time: 60}
seed: 2112
