# Evaluation scenario route_w2010_turn_left_then_room (route + go, willow-2010); see ../README.md.
# Down the north corridor (east), left into the branch at the north room, and into it.
schema: factorgraph_nl/scenario@1
map: willow-2010
places: willow-2010.places.yaml
command: Go down the hall, then turn left and go into the north room.
robot: {xy: [21.0, 54.3]}
people: []
limits: {max_time: 90}
seed: 2116
