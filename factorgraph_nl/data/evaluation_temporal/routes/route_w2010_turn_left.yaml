# Evaluation scenario route_w2010_turn_left (route, willow-2010); see ../README.md.
# In the north corridor, the way on runs east; the first junction ahead has a branch north
# (left), to the north room.
schema: factorgraph_nl/scenario@1
map: willow-2010
places: willow-2010.places.yaml
command: Turn left.
robot: {xy: [28.0, 52.4]}
people: []
limits: {max_time: 60}
seed: 2110
